#include "reflection/api/frame_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>
#include <limits>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/base/run_concurrently.h"
#include "engine/gpu/descriptors.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/distant_envmap.h"
#include "reflection/api/edge_pass.h"
#include "reflection/api/frame_slot.h"
#include "reflection/api/host_instance.h"
#include "reflection/api/reflector_patches.h"
#include "reflection/api/second_images.h"
#include "engine/base/error.h"
#include "reflection/shape/ellipsoid_transform.h"
#include "reflection/shape/sphere_lens.h"
#include "reflection/shape/sphere_shadow.h"
#include "reflection/solver/reflector_model.h"
#include "shared/render_types.h"
#include "shared/shading.h"

namespace spec::reflection::api {
namespace {

// Every pipeline the frame's reflectors need that is not made yet (solver
// variants, the edge pass's), compiled at once: a driver that compiles on the
// CPU takes a core per pipeline (lavapipe: the solver's and the edge pass's
// four pipelines took about 0.3 s in turn at a one-frame render's start).
void preparePipelines(SpecularContext_T& c, const FramePlan& plan) {
  std::vector<std::function<void()>> tasks;
  std::set<std::array<uint32_t, 4>> variants;
  for (const PlannedReflector& x : plan.reflectors) {
    if (!x.onScreen || hasSolverPipeline(c.solverPass, x.params)) continue;
    if (variants.insert({x.params.kinds.x, x.params.kinds.y, x.params.kinds.z, x.params.flags & SPEC_SOLVER_SECOND_IMAGE})
            .second)
      tasks.push_back([&c, params = x.params] { prepareSolverPipeline(c.gpu.device, c.solverPass, params); });
  }
  addMissingEdgePipelines(c, plan, tasks);
  runConcurrently(tasks);
}

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
// SpecularLightShadow::layerCount of nested orthographic maps (shadow_lookup.glsl).
constexpr uint32_t kMaxNestedShadowLayers = 4;

static_assert(sizeof(SpecularLight) == sizeof(gpu_shared::LightData), "SpecularLight is LightData");
static_assert(sizeof(SpecularLightShadow) == sizeof(gpu_shared::LightShadow),
              "SpecularLightShadow is LightShadow");

[[noreturn]] void bad(const std::string& message) {
  apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, message);
}

glm::mat4 matrix(const float* m, const std::string& name) {
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(m[i])) bad(name + " is not finite");
  return glm::make_mat4(m);
}

// The uniform scale of a similarity (rotation, translation, uniform positive
// scale), or an error naming `name`.
float similarityScale(const glm::mat4& m, const std::string& name) {
  const glm::mat3 a(m);
  const float scale = glm::length(a[0]);
  const float tolerance = 1e-4f;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(glm::length(a[i]) - scale) > tolerance * scale)
      bad(name + " is not a similarity (its axes have different lengths)");
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(glm::dot(a[i], a[j])) > tolerance * scale * scale)
        bad(name + " is not a similarity (its axes are not orthogonal)");
  }
  if (!(scale > 0.0f) || glm::determinant(a) <= 0.0f)
    bad(name + " is degenerate or mirrors (determinant <= 0)");
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    bad(name + " is not affine (its last row is not 0 0 0 1)");
  return scale;
}

// False when the sphere lies entirely outside one clip plane of
// `viewProjection` (Vulkan clip space, 0 <= z <= w).
bool sphereOnScreen(const glm::mat4& viewProjection, const glm::vec3& center, float radius) {
  const glm::mat4 t = glm::transpose(viewProjection);
  const glm::vec4 planes[] = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[2], t[3] - t[2]};
  for (const glm::vec4& plane : planes) {
    const float length = glm::length(glm::vec3(plane));
    if (length == 0.0f) continue;
    if (glm::dot(glm::vec3(plane), center) + plane.w < -radius * length) return false;
  }
  return true;
}

void checkProjection(const glm::mat4& p) {
  if (p[2][3] != -1.0f || p[3][3] != 0.0f || p[0][0] == 0.0f || p[1][1] == 0.0f)
    bad("frame.projection is not a right-handed perspective projection (column 2 row 3 must be "
        "-1, column 3 row 3 0)");
  // NDC depth (p22 z + p32) / -z at view distances 1 and 2: it must grow.
  const float near = (p[2][2] * -1.0f + p[3][2]) / 1.0f;
  const float far = (p[2][2] * -2.0f + p[3][2]) / 2.0f;
  if (!(far > near)) bad("frame.projection maps far points to smaller depth (reversed Z is not supported)");
}

void checkMaterial(const SpecularMaterial& m, const SpecularMesh_T& mesh, const std::string& name) {
  const float values[] = {m.baseColor[0], m.baseColor[1], m.baseColor[2], m.emissive[0],
                          m.emissive[1],  m.emissive[2],  m.metallic,     m.roughness};
  for (float v : values)
    if (!std::isfinite(v)) bad(name + ".material has a non-finite factor");
  if (m.baseColorView && !m.baseColorSampler) bad(name + ".material.baseColorView has no sampler");
  if (m.baseColorView && !mesh.desc.uvs.buffer)
    bad(name + ".material.baseColorView is set but its mesh has no uvs");
}

const SpecularMesh_T& liveMesh(const SpecularContext_T& c, SpecularMesh mesh, const std::string& name) {
  if (!mesh || mesh->owner != &c || mesh->destroyed) bad(name + " is not a live mesh of this context");
  return *mesh;
}


// The rectangle of the target a ball (world centre, radius w) projects into,
// within the extent: the projections of the corners of the cube about the
// ball aligned with the view's axes bound it, as long as the cube lies in
// front of the eye (else the whole extent). One pixel to spare on each side.
VkRect2D screenRectOfBall(const glm::mat4& view, const glm::mat4& projection, VkExtent2D extent,
                          const glm::vec4& ball) {
  const VkRect2D whole{{0, 0}, extent};
  const glm::vec3 center(view * glm::vec4(glm::vec3(ball), 1.0f));
  const float radius = ball.w;
  if (!(-center.z - radius > 1e-6f * std::max(1.0f, radius))) return whole;
  glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 offset((corner & 1) ? radius : -radius, (corner & 2) ? radius : -radius,
                           (corner & 4) ? radius : -radius);
    const glm::vec4 clip = projection * glm::vec4(center + offset, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  const glm::vec2 size(float(extent.width), float(extent.height));
  lo = glm::floor((lo * 0.5f + 0.5f) * size) - 1.0f;
  hi = glm::ceil((hi * 0.5f + 0.5f) * size) + 1.0f;
  if (!std::isfinite(lo.x + lo.y + hi.x + hi.y)) return whole;
  const glm::vec2 x0 = glm::clamp(lo, glm::vec2(0.0f), size), x1 = glm::clamp(hi, glm::vec2(0.0f), size);
  VkRect2D rect;
  rect.offset = {int32_t(x0.x), int32_t(x0.y)};
  rect.extent = {uint32_t(std::max(0.0f, x1.x - x0.x)), uint32_t(std::max(0.0f, x1.y - x0.y))};
  // Wholly off screen (the frustum test is looser): a pixel, where it has none.
  if (rect.extent.width == 0 || rect.extent.height == 0) return {{0, 0}, {1, 1}};
  return rect;
}

// How much an analytic reflector's own mesh, when its bounds are not given,
// may stand out of the shape (a tessellation whose faces are tangent to it).
constexpr float kAnalyticMeshSlack = 0.02f;

// Radians to spare in the hidden-instance test, for float rounding in the
// solver's own facing tests near the caps' rims.
constexpr float kHiddenMargin = 1e-3f;

// The planes, in world space, whose positive sides hold what projects into
// `rect` (for points in front of the eye): pixel x >= x0 is
// (row 0 - x0 row 3) . X >= 0 with worldToPixels' rows, and so on.
std::array<glm::vec4, 4> rectPlanes(const glm::mat4& worldToPixels, const VkRect2D& rect) {
  const glm::mat4 rows = glm::transpose(worldToPixels);
  const glm::vec4 corners = rectCorners(rect);
  return {rows[0] - corners.x * rows[3], corners.z * rows[3] - rows[0], rows[1] - corners.y * rows[3],
          corners.w * rows[3] - rows[1]};
}

// True when every reflection of the ball in the convex sphere mirror x lands
// outside its screen rectangle: the lens of the sphere that can hold them
// (sphere_lens.h) lies beyond one of the rectangle's edges. The sphere must
// lie in front of the eye, where those edges are planes through it.
bool reflectionsOutsideRect(const FramePlan& plan, const PlannedReflector& x, const glm::vec4& ball) {
  const glm::mat4 toPixels = plan.worldToPixels();
  const glm::vec4 w = glm::transpose(toPixels)[3];
  if (!(glm::dot(glm::vec3(w), glm::vec3(x.convexSphere)) + w.w > x.convexSphere.w * glm::length(glm::vec3(w))))
    return false;
  // What it cannot show at all is SPECULAR_SKIP_HIDDEN_INSTANCES' to skip.
  if (ballHiddenFromSphere(x.convexSphere, plan.eye, ball, kHiddenMargin)) return false;
  const std::optional<ReflectionLens> lens = reflectionLensOfBall(x.convexSphere, plan.eye, ball, kHiddenMargin);
  if (!lens) return false;
  for (const glm::vec4& plane : rectPlanes(toPixels, x.screenRect))
    if (lensMaximum(*lens, plane) < 0.0f) return true;
  return false;
}

// Which instances a reflector solves and draws: all but what the skipping
// rules prove it cannot show.
std::vector<uint8_t> solvedInstances(const SpecularContext_T& c, const FramePlan& plan, const PlannedReflector& x) {
  const SpecularFrameDesc& f = *plan.frame;
  std::vector<uint8_t> solves(f.instanceCount, 1);
  const bool hidden = !(c.desc.disabledSkipRules & SPECULAR_SKIP_HIDDEN_INSTANCES);
  const bool outside = !(c.desc.disabledSkipRules & SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT);
  if (x.convexSphere.w > 0.0f && (hidden || outside)) {
    for (uint32_t i = 0; i < f.instanceCount; ++i) {
      const glm::vec4 ball = worldBounds(*f.instances[i].mesh, plan.objectToWorld[i]);
      if (!(ball.w > 0.0f)) continue;
      if ((hidden && ballHiddenFromSphere(x.convexSphere, plan.eye, ball, kHiddenMargin)) ||
          (outside && reflectionsOutsideRect(plan, x, ball)))
        solves[i] = 0;
    }
  }
  // Never drawn in itself (the compaction and the reflected pass skip it).
  if (!(c.desc.disabledSkipRules & SPECULAR_SKIP_REFLECTOR_OWN_VERTICES) && x.host->instance < f.instanceCount)
    solves[x.host->instance] = 0;
  return solves;
}

}  // namespace

FramePlan planFrame(SpecularContext_T& c, const SpecularFrameDesc& f) {
  FramePlan plan;
  plan.frame = &f;
  if (f.frameSlot >= c.desc.framesInFlight)
    bad("frame.frameSlot " + std::to_string(f.frameSlot) + " is not below framesInFlight " +
        std::to_string(c.desc.framesInFlight));
  plan.slotIndex = f.frameSlot;
  if (f.extent.width == 0 || f.extent.height == 0) bad("frame.extent is empty");
  if (!f.colorImage || !f.colorView || !f.maskView) bad("frame.colorImage, colorView and maskView must be set");
  if (f.instanceCount > 0 && !f.instances) bad("frame.instances is null");
  if (f.reflectorCount > 0 && !f.reflectors) bad("frame.reflectors is null");
  if (f.lightCount > 0 && !f.lights) bad("frame.lights is null");
  if (!(f.maskDepthTolerance >= 0.0f) || !std::isfinite(f.maskDepthTolerance))
    bad("frame.maskDepthTolerance must be finite and not negative");

  const glm::mat4 view = matrix(f.view, "frame.view");
  const glm::mat4 projection = matrix(f.projection, "frame.projection");
  checkProjection(projection);
  plan.viewProjection = projection * view;
  plan.eye = glm::vec3(glm::inverse(view)[3]);
  plan.projection22 = projection[2][2];
  plan.projection32 = projection[3][2];
  // Focal length in pixels; a pinhole's density grows as 1 / cos^2 off axis,
  // so the corners (half-diagonal) give the largest.
  const float focal = std::abs(projection[1][1]) * 0.5f * float(f.extent.height);
  const float halfDiagonalSquared =
      0.25f * (float(f.extent.width) * float(f.extent.width) +
               float(f.extent.height) * float(f.extent.height));
  const SolverView worldView{plan.eye, focal + halfDiagonalSquared / focal};

  uint64_t vertices = 0, indices = 0, edgeVertices = 0;
  const bool edges = c.edges.mode != SPECULAR_EDGES_VERTICES;
  plan.objectToWorld.resize(f.instanceCount);
  for (uint32_t i = 0; i < f.instanceCount; ++i) {
    const std::string name = "frame.instances[" + std::to_string(i) + "]";
    const SpecularInstance& instance = f.instances[i];
    const SpecularMesh_T& mesh = liveMesh(c, instance.mesh, name + ".mesh");
    checkMaterial(instance.material, mesh, name);
    plan.objectToWorld[i] = matrix(instance.objectToWorld, name + ".objectToWorld");
    if (std::abs(glm::determinant(glm::mat3(plan.objectToWorld[i]))) == 0.0f)
      bad(name + ".objectToWorld is singular");
    plan.firstVertex.push_back(uint32_t(vertices));
    plan.drawn.push_back(drawEntry(mesh, plan.objectToWorld[i], instance.material,
                                   uint32_t(vertices), uint32_t(indices)));
    vertices += mesh.desc.vertexCount;
    indices += mesh.desc.indexCount;
    if (edges) {
      plan.drawn.back().edgeFirst = uint32_t(std::min<uint64_t>(edgeVertices, UINT32_MAX));
      plan.drawn.back().edgeCapacity = uint32_t(std::min<uint64_t>(edgeSlots(mesh.desc.indexCount), UINT32_MAX));
      edgeVertices += edgeSlots(mesh.desc.indexCount);
    }
    if (vertices > UINT32_MAX || indices > UINT32_MAX || edgeVertices > UINT32_MAX)
      bad("frame.instances: more than 2^32 - 1 vertices or indices in all");
  }
  plan.worldVertices = uint32_t(vertices);
  plan.indices = uint32_t(indices);
  plan.edgeVertices = uint32_t(edgeVertices);

  for (uint32_t r = 0; r < f.reflectorCount; ++r) {
    const std::string name = "frame.reflectors[" + std::to_string(r) + "]";
    const SpecularReflector& host = f.reflectors[r];
    PlannedReflector& x = plan.reflectors.emplace_back();
    x.host = &host;
    if (!host.shape || host.shape->owner != &c || host.shape->destroyed)
      bad(name + ".shape is not a live reflector shape of this context");
    x.shape = host.shape;
    const SpecularMesh_T& mesh = liveMesh(c, host.mesh, name + ".mesh");
    checkMaterial(host.material, mesh, name);
    if (host.instance != UINT32_MAX && host.instance >= f.instanceCount)
      bad(name + ".instance " + std::to_string(host.instance) + " is out of range (" +
          std::to_string(f.instanceCount) + " instances)");
    const glm::mat4 objectToWorld = matrix(host.objectToWorld, name + ".objectToWorld");
    x.drawEntry = uint32_t(plan.drawn.size());
    plan.drawn.push_back(drawEntry(mesh, objectToWorld, host.material, 0, 0));
    x.cubeMap = x.shape->kind == SPECULAR_REFLECTOR_MESH;
    ReflectorModel model = x.shape->model;
    glm::vec3 center;
    float radius;
    if (x.cubeMap) {
      // The cube map is in the reflector's own space: solve there.
      x.localToWorld = objectToWorld;
      x.scale = similarityScale(objectToWorld, name + ".objectToWorld");
      x.worldToLocal = glm::inverse(objectToWorld);
      center = glm::vec3(objectToWorld * glm::vec4(x.shape->boundsCenter, 1.0f));
      radius = x.scale * x.shape->boundsRadius;
    } else {
      // An ellipsoid's affine image is an ellipsoid: solve in world space.
      Ellipsoid world;
      try {
        world = transformEllipsoid(x.shape->ellipsoid, objectToWorld);
      } catch (const Error& error) {
        bad(name + ".objectToWorld: " + error.what());
      }
      model = analyticReflector(world, glm::vec3(objectToWorld * glm::vec4(x.shape->origin, 1.0f)),
                                x.shape->side);
      model.clip = transformClipPlane(x.shape->model.clip, x.shape->origin, objectToWorld);
      center = world.center;
      radius = std::max({world.radii.x, world.radii.y, world.radii.z});
      const float smallest = std::min({world.radii.x, world.radii.y, world.radii.z});
      // A sphere, or an ellipsoid whose radii are equal in the world.
      if (x.shape->side == MirrorSide::Outside && smallest >= radius * (1.0f - 1e-5f))
        x.convexSphere = glm::vec4(center, smallest);
    }
    x.depthScale = std::max(radius, 1e-6f);
    x.onScreen = plan.worldVertices > 0 && sphereOnScreen(plan.viewProjection, center, radius);
    if (!x.onScreen) continue;
    x.screenRect = {{0, 0}, f.extent};
    if (!(c.desc.disabledSkipRules & SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT)) {
      // The pixels the reflector covers: its mesh's, inside the mesh's bounds
      // when the host gives them, else inside the shape's.
      glm::vec4 bounds = worldBounds(mesh, objectToWorld);
      if (!(bounds.w > 0.0f))
        bounds = glm::vec4(center, radius * (x.cubeMap ? 1.0f : 1.0f + kAnalyticMeshSlack));
      x.screenRect = screenRectOfBall(view, projection, f.extent, bounds);
      x.cullTriangles = true;
    }
    const SolverView localView{glm::vec3(x.worldToLocal * glm::vec4(plan.eye, 1.0f)),
                               worldView.pixelsPerRadian};
    x.params = makeSolverParams(model, localView, c.solver, plan.worldVertices);
    x.solves = solvedInstances(c, plan, x);
    planDistant(c, plan, x, worldView.pixelsPerRadian);
  }

  plan.lightCount = f.lightCount;
  plan.ownShadows = planOwnShadows(c, f);
  if (plan.ownShadows) {
    for (uint32_t i = 0; i < f.instanceCount; ++i)
      plan.ownShadows->casters.push_back({f.instances[i].mesh, i});
    for (const PlannedReflector& x : plan.reflectors)
      if (x.host->instance == UINT32_MAX) plan.ownShadows->casters.push_back({x.host->mesh, x.drawEntry});
  }
  const SpecularShadowMaps& s = f.shadows;
  if (s.depthArrayView) {
    if (s.layerCount == 0 || !s.layerMatrices) bad("frame.shadows: layerCount and layerMatrices must be set");
    if (f.lightCount > 0 && !s.lightShadows) bad("frame.shadows.lightShadows is null");
    for (uint32_t i = 0; i < f.lightCount; ++i) {
      const SpecularLightShadow& ls = s.lightShadows[i];
      const bool nested = ls.perspective == 0 && ls.layerCount >= 2 && ls.layerCount <= kMaxNestedShadowLayers;
      if (ls.layerCount != 0 && ls.layerCount != 1 && ls.layerCount != 6 && !nested)
        bad("frame.shadows.lightShadows[" + std::to_string(i) +
            "].layerCount must be 0, 1, 6, or 2 to 4 with perspective 0");
      if (uint64_t(ls.firstLayer) + ls.layerCount > s.layerCount)
        bad("frame.shadows.lightShadows[" + std::to_string(i) + "] names layers beyond layerCount " +
            std::to_string(s.layerCount));
    }
  }
  addSecondImages(c, plan);
  preparePipelines(c, plan);
  return plan;
}

glm::vec4 worldBounds(const SpecularMesh_T& mesh, const glm::mat4& objectToWorld) {
  const SpecularMeshDesc& d = mesh.desc;
  const glm::vec3 c(d.boundsCenter[0], d.boundsCenter[1], d.boundsCenter[2]);
  if (!(d.boundsRadius > 0.0f) || !std::isfinite(d.boundsRadius) || !std::isfinite(c.x + c.y + c.z))
    return glm::vec4(0.0f);
  const glm::mat3 m(objectToWorld);
  const float stretch = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  return glm::vec4(glm::vec3(objectToWorld * glm::vec4(c, 1.0f)), d.boundsRadius * stretch);
}

glm::vec4 rectCorners(const VkRect2D& rect) {
  const glm::vec2 origin(float(rect.offset.x), float(rect.offset.y));
  return glm::vec4(origin, origin + glm::vec2(float(rect.extent.width), float(rect.extent.height)));
}

glm::mat4 FramePlan::worldToPixels() const {
  // Clip x, y in [-w, w] to framebuffer pixels: (x / w * 0.5 + 0.5) * size.
  const glm::vec2 half = 0.5f * glm::vec2(float(frame->extent.width), float(frame->extent.height));
  glm::mat4 viewport(1.0f);
  viewport[0][0] = half.x;
  viewport[1][1] = half.y;
  viewport[3][0] = half.x;
  viewport[3][1] = half.y;
  // Rows 0 and 1 of the product are x, y in pixels times w; row 3 is clip w.
  return viewport * viewProjection;
}

namespace {

// One set per distinct mesh and per distinct base colour image this frame.
class SetCache {
 public:
  SetCache(SpecularContext_T& c, FrameSlot& slot) : c_(c), slot_(slot) {}

  VkDescriptorSet mesh(const SpecularMesh_T& mesh) {
    auto [it, added] = meshes_.try_emplace(&mesh, VK_NULL_HANDLE);
    if (!added) return it->second;
    const SpecularMeshDesc& d = mesh.desc;
    it->second = gpu::allocateDescriptorSet(c_.gpu.device, slot_.pool, c_.pipelines.meshSet);
    gpu::DescriptorWriter(it->second)
        .buffer(SPEC_HOST_MESH_POSITIONS, kStorage, d.positions.buffer)
        .buffer(SPEC_HOST_MESH_NORMALS, kStorage, d.normals.buffer)
        .buffer(SPEC_HOST_MESH_UVS, kStorage, d.uvs.buffer ? d.uvs.buffer : d.positions.buffer)
        .buffer(SPEC_HOST_MESH_INDICES, kStorage, d.indexBuffer)
        .update(c_.gpu.device);
    return it->second;
  }

  VkDescriptorSet texture(const SpecularMaterial& m) {
    const std::pair<VkImageView, VkSampler> key =
        m.baseColorView ? std::make_pair(m.baseColorView, m.baseColorSampler)
                        : std::make_pair(c_.white.view, c_.pointSampler);
    auto [it, added] = textures_.try_emplace(key, VK_NULL_HANDLE);
    if (!added) return it->second;
    it->second = gpu::allocateDescriptorSet(c_.gpu.device, slot_.pool, c_.pipelines.textureSet);
    gpu::DescriptorWriter(it->second)
        .image(SPEC_HOST_DRAW_BASE_COLOR, kSampled, key.first, kReadOnly, key.second)
        .update(c_.gpu.device);
    return it->second;
  }

 private:
  SpecularContext_T& c_;
  FrameSlot& slot_;
  std::map<const SpecularMesh_T*, VkDescriptorSet> meshes_;
  std::map<std::pair<VkImageView, VkSampler>, VkDescriptorSet> textures_;
};

uint32_t distinctTextures(const SpecularFrameDesc& f) {
  std::vector<VkImageView> views;
  for (uint32_t i = 0; i < f.instanceCount; ++i) views.push_back(f.instances[i].material.baseColorView);
  for (uint32_t i = 0; i < f.reflectorCount; ++i) views.push_back(f.reflectors[i].material.baseColorView);
  std::sort(views.begin(), views.end());
  return uint32_t(std::unique(views.begin(), views.end()) - views.begin()) + 1;
}

void writeUploads(const FramePlan& plan, FrameSlot& slot) {
  const SpecularFrameDesc& f = *plan.frame;
  std::memcpy(slot.instances.mapped, plan.drawn.data(),
              plan.drawn.size() * sizeof(gpu_shared::HostInstance));
  if (f.lightCount > 0)
    std::memcpy(slot.lights.mapped, f.lights, f.lightCount * sizeof(SpecularLight));
  auto* shadows = static_cast<gpu_shared::LightShadow*>(slot.lightShadows.mapped);
  for (uint32_t i = 0; i < f.lightCount; ++i) {
    shadows[i] = gpu_shared::LightShadow{};  // unshadowed unless the host's maps say otherwise
    if (f.shadows.depthArrayView) std::memcpy(&shadows[i], &f.shadows.lightShadows[i], sizeof(shadows[i]));
  }
  if (f.shadows.depthArrayView)
    std::memcpy(slot.shadowMatrices.mapped, f.shadows.layerMatrices,
                size_t(f.shadows.layerCount) * 16 * sizeof(float));
  if (plan.ownShadows) {
    std::memcpy(shadows, plan.ownShadows->plan.lights.data(), f.lightCount * sizeof(shadows[0]));
    std::memcpy(slot.shadowMatrices.mapped, plan.ownShadows->plan.layers.data(),
                plan.ownShadows->plan.layers.size() * sizeof(glm::mat4));
  }
  auto* commands = static_cast<VkDrawIndexedIndirectCommand*>(slot.initialCommands.mapped);
  for (uint32_t i = 0; i < f.instanceCount; ++i)
    commands[i] = {0, 1, plan.drawn[i].compactedFirst, 0, i};
}

}  // namespace

void bindFrame(SpecularContext_T& c, FramePlan& plan) {
  const SpecularFrameDesc& f = *plan.frame;
  FrameSlot& slot = c.slots[plan.slotIndex];
  SlotNeeds needs;
  needs.extent = f.extent;
  needs.reflectors = uint32_t(plan.reflectors.size());
  needs.worldVertices = plan.worldVertices;
  needs.indices = plan.indices;
  needs.edgeVertices = plan.edgeVertices;
  needs.instances = f.instanceCount;
  needs.drawn = uint32_t(plan.drawn.size());
  needs.lights = f.lightCount;
  needs.shadowLayers = f.shadows.depthArrayView ? f.shadows.layerCount
                      : plan.ownShadows        ? uint32_t(plan.ownShadows->plan.layers.size())
                                               : 0;
  needs.meshSets = f.instanceCount + uint32_t(plan.reflectors.size());
  needs.textureSets = distinctTextures(f);
  prepareFrameSlot(c, slot, needs);
  writeUploads(plan, slot);

  SetCache cache(c, slot);
  for (uint32_t i = 0; i < f.instanceCount; ++i) {
    plan.instanceMeshSets.push_back(cache.mesh(*f.instances[i].mesh));
    plan.instanceTextureSets.push_back(cache.texture(f.instances[i].material));
  }
  if (plan.ownShadows) {
    for (OwnShadowFrame::Caster& caster : plan.ownShadows->casters) caster.meshSet = cache.mesh(*caster.mesh);
    bindOwnShadows(c, plan, slot);
  }
  const VkDevice device = c.gpu.device;
  const VkImageView shadowView = f.shadows.depthArrayView ? f.shadows.depthArrayView
                                 : plan.ownShadows        ? slot.ownShadows.depth.view
                                                          : c.noShadowsArrayView;
  const VkImageLayout shadowLayout = f.shadows.depthArrayView ? f.shadows.layout : kReadOnly;
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    PlannedReflector& x = plan.reflectors[r];
    if (!x.onScreen) continue;
    const SlotReflector& buffers = slot.reflectors[r];
    x.meshSet = cache.mesh(x.patch ? x.shape->patches->sorted : *x.host->mesh);  // patch_pass.h
    x.textureSet = cache.texture(x.host->material);
    x.computeSet = gpu::allocateDescriptorSet(device, slot.pool, c.pipelines.computeSet);
    gpu::DescriptorWriter(x.computeSet)
        .buffer(SPEC_HOST_COMPUTE_RESULTS, kStorage, buffers.results.buffer)
        .buffer(SPEC_HOST_COMPUTE_COMPACTED, kStorage, buffers.compacted.buffer)
        .buffer(SPEC_HOST_COMPUTE_COMMANDS, kStorage, buffers.commands.buffer)
        .buffer(SPEC_HOST_COMPUTE_LOCAL, kStorage, buffers.local.buffer)
        .buffer(SPEC_HOST_COMPUTE_INSTANCES, kStorage, slot.instances.buffer)
        .update(device);
    x.drawSet = gpu::allocateDescriptorSet(device, slot.pool, c.pipelines.drawSet);
    gpu::DescriptorWriter(x.drawSet)
        .buffer(SPEC_HOST_DRAW_INSTANCES, kStorage, slot.instances.buffer)
        .buffer(SPEC_HOST_DRAW_RESULTS, kStorage, buffers.results.buffer)
        .buffer(SPEC_HOST_DRAW_LIGHTS, kStorage, slot.lights.buffer)
        .buffer(SPEC_HOST_DRAW_SHADOWS, kStorage, slot.lightShadows.buffer)
        .buffer(SPEC_HOST_DRAW_SHADOW_MATRICES, kStorage, slot.shadowMatrices.buffer)
        .image(SPEC_HOST_DRAW_SHADOW_MAP, kSampled, shadowView, shadowLayout, c.shadowSampler)
        .image(SPEC_HOST_DRAW_BACK_DEPTH, kSampled, slot.backDepth.depthView, kReadOnly, c.pointSampler)
        .image(SPEC_HOST_DRAW_MASK, kSampled, f.maskView, f.maskLayout, c.pointSampler)
        .image(SPEC_HOST_DRAW_REFLECTION, kSampled, slot.reflection.view, kReadOnly, c.pointSampler)
        .update(device);
    const bool cube = x.shape->model.evaluation == ReflectorEvaluation::CubeMap;
    x.solverSet = bindSolverBuffers(device, c.solverPass, slot.pool, buffers.local.buffer,
                                    buffers.results.buffer, cube ? &x.shape->cube : nullptr);
  }
}

}  // namespace spec::reflection::api

// Meshes (host buffers by reference) and reflector shapes (in their own
// space), and their release once no frame in flight can use them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/image.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_state.h"
#include "reflection/api/cube_build.h"
#include "reflection/api/reflector_patches.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection::api {
namespace {

uint32_t floatsOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32_SFLOAT: return 2;
    case VK_FORMAT_R32G32B32_SFLOAT: return 3;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 4;
    default: return 0;
  }
}

// Checks one stream against its buffer's size (vkGetBufferMemoryRequirements
// gives at least the buffer's size, so the check never refuses a valid stream).
void checkStream(VkDevice device, const SpecularVertexStream& s, const char* name,
                 bool positionOrNormal, uint32_t lastVertex) {
  const std::string field = std::string("desc.") + name;
  if (!s.buffer) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, field + ".buffer is null");
  const uint32_t floats = floatsOf(s.format);
  const bool formatOk = positionOrNormal ? (floats == 3 || floats == 4) : floats == 2;
  if (!formatOk)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            field + ".format " + std::to_string(int(s.format)) + " is not " +
                (positionOrNormal ? "R32G32B32_SFLOAT or R32G32B32A32_SFLOAT" : "R32G32_SFLOAT"));
  if (s.offset % 4 != 0 || s.stride % 4 != 0 || s.stride < 4 * floats)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            field + ": offset " + std::to_string(s.offset) + " and stride " +
                std::to_string(s.stride) + " must be multiples of 4, the stride at least " +
                std::to_string(4 * floats));
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, s.buffer, &requirements);
  const VkDeviceSize end = s.offset + VkDeviceSize(lastVertex) * s.stride + 4 * floats;
  if (end > requirements.size)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            field + ": vertex " + std::to_string(lastVertex) + " ends at byte " +
                std::to_string(end) + ", beyond the buffer (" + std::to_string(requirements.size) +
                " bytes)");
}

SpecularMeshDesc readMeshDesc(VkDevice device, const SpecularMeshDesc* in) {
  // Version 0.2.0's struct ended before the bounds: read what the host has.
  checkStruct(in, SPECULAR_STRUCT_TYPE_MESH_DESC, offsetof(SpecularMeshDesc, boundsCenter), "desc");
  SpecularMeshDesc d{};
  std::memcpy(&d, in, std::min<size_t>(in->structSize, sizeof(d)));
  if (d.vertexCount == 0) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.vertexCount is 0");
  if (uint64_t(d.firstVertex) + d.vertexCount > UINT32_MAX)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.firstVertex + vertexCount exceeds 2^32 - 1");
  const uint32_t last = d.firstVertex + d.vertexCount - 1;
  checkStream(device, d.positions, "positions", true, last);
  checkStream(device, d.normals, "normals", true, last);
  if (d.uvs.buffer) checkStream(device, d.uvs, "uvs", false, last);
  if (!d.indexBuffer) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.indexBuffer is null");
  if (d.indexType != VK_INDEX_TYPE_UINT32 && d.indexType != VK_INDEX_TYPE_UINT16)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.indexType must be UINT32 or UINT16");
  if (d.indexCount == 0 || d.indexCount % 3 != 0)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.indexCount " + std::to_string(d.indexCount) +
                                                 " is not a positive multiple of 3");
  if (d.indexOffset % 4 != 0)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.indexOffset must be a multiple of 4");
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, d.indexBuffer, &requirements);
  const VkDeviceSize end =
      d.indexOffset + VkDeviceSize(d.indexCount) * (d.indexType == VK_INDEX_TYPE_UINT16 ? 2 : 4);
  if (end > requirements.size)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc: " + std::to_string(d.indexCount) + " indices end at byte " + std::to_string(end) +
                ", beyond the index buffer (" + std::to_string(requirements.size) + " bytes)");
  return d;
}

bool finite(const float* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// An open analytic reflector's plane n . (P - O) <= w, object space.
glm::vec4 clipPlane(const SpecularReflectorShapeDesc& d) {
  const glm::vec4 clip = glm::make_vec4(d.clipPlane);
  const float length = glm::length(glm::vec3(clip));
  if (!finite(d.clipPlane, 4) || !(length == 0.0f || std::abs(length - 1.0f) <= 1e-4f))
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.clipPlane must be finite with a unit (or all-zero) normal");
  return length == 0.0f ? glm::vec4(0.0f) : clip;
}

void buildShape(SpecularContext_T& c, const SpecularReflectorShapeDesc& d,
                SpecularReflectorShape_T& shape) {
  shape.kind = d.kind;
  const MirrorSide side = d.concave ? MirrorSide::Inside : MirrorSide::Outside;
  if (!finite(d.center, 3) || !finite(d.radii, 3) || !finite(d.axes, 9) || !finite(d.origin, 3))
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc: center, radii, axes and origin must be finite");
  if (d.kind == SPECULAR_REFLECTOR_SPHERE || d.kind == SPECULAR_REFLECTOR_ELLIPSOID) {
    Ellipsoid e;
    e.center = glm::make_vec3(d.center);
    const bool sphere = d.kind == SPECULAR_REFLECTOR_SPHERE;
    e.radii = sphere ? glm::vec3(d.radii[0]) : glm::make_vec3(d.radii);
    if (!(e.radii.x > 0.0f && e.radii.y > 0.0f && e.radii.z > 0.0f))
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.radii must be positive");
    const bool noAxes = std::all_of(d.axes, d.axes + 9, [](float v) { return v == 0.0f; });
    if (!sphere && !noAxes) e.axes = glm::make_mat3(d.axes);
    const glm::vec3 origin = sphere ? e.center : glm::make_vec3(d.origin);
    shape.model = analyticReflector(e, origin, side);  // refuses an O outside
    shape.model.clip = clipPlane(d);
    shape.ellipsoid = e;
    shape.origin = origin;
    shape.side = side;
    shape.boundsCenter = e.center;
    shape.boundsRadius = std::max({e.radii.x, e.radii.y, e.radii.z});
    return;
  }
  if (d.kind != SPECULAR_REFLECTOR_MESH)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.kind " + std::to_string(int(d.kind)) + " is unknown");
  if (!d.mesh || d.mesh->owner != &c || d.mesh->destroyed)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.mesh is not a live mesh of this context");
  if (!d.uploadCommandBuffer)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.uploadCommandBuffer is null");
  const glm::vec3 origin = glm::make_vec3(d.origin);
  const uint32_t faceSize = d.cubeFaceSize ? d.cubeFaceSize : 256;
  shape.boundsRadius = checkStarShaped(d, d.mesh->desc, origin);
  shape.boundsCenter = origin;
  // The texels live on the GPU only (built below); the model carries the
  // cube's size and O for the solver's parameters.
  auto cube = std::make_shared<ReflectorCubeMap>();
  cube->faceSize = faceSize;
  cube->origin = origin;
  shape.model = cubeMapReflector(cube, side);
  // Several reflections per vertex (reflector_patches.h): a mirror seen
  // from outside, split where it is not convex.
  if (c.desc.severalReflections && side == MirrorSide::Outside) {
    PatchSplit split = splitIntoPatches(d.cpuPositions, d.mesh->desc.vertexCount, d.cpuIndices,
                                        d.mesh->desc.indexCount, shape.boundsRadius);
    split.pieces = patchPieces(d.cpuPositions, d.mesh->desc.vertexCount, d.cpuIndices, d.mesh->desc.indexCount,
                               split, origin, faceSize);
    if (split.count > 1) shape.patches = createPatches(c, *d.mesh, d.cpuIndices, split);
  }
  recordCubeBuild(c, d.uploadCommandBuffer, *d.mesh, origin, faceSize, shape.boundsRadius, shape.cube,
                  shape.patches.get());
}

// Queues `release` until every slot has been recorded again.
void defer(SpecularContext_T& c, std::function<void()> release) {
  c.deferred.push_back({(1u << c.desc.framesInFlight) - 1u, std::move(release)});
}

}  // namespace
}  // namespace spec::reflection::api

using namespace spec::reflection::api;

extern "C" {

SpecularResult specularCreateMesh(SpecularContext context, const SpecularMeshDesc* desc,
                                  SpecularMesh* mesh) {
  if (mesh) *mesh = nullptr;
  if (!context) return SPECULAR_ERROR_INVALID_ARGUMENT;
  return guarded(context->desc.log, context->desc.logUserData, "specularCreateMesh", [&] {
    if (!mesh) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "mesh (the output) is null");
    auto m = std::make_unique<SpecularMesh_T>();
    m->owner = context;
    m->desc = readMeshDesc(context->gpu.device, desc);
    *mesh = m.get();
    context->meshes.push_back(std::move(m));
  });
}

void specularDestroyMesh(SpecularContext context, SpecularMesh mesh) {
  if (!context || !mesh || mesh->owner != context || mesh->destroyed) return;
  mesh->destroyed = true;
  defer(*context, [context, mesh] {
    auto& list = context->meshes;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [mesh](const auto& m) { return m.get() == mesh; }),
               list.end());
  });
}

SpecularResult specularCreateReflectorShape(SpecularContext context,
                                            const SpecularReflectorShapeDesc* desc,
                                            SpecularReflectorShape* shape) {
  if (shape) *shape = nullptr;
  if (!context) return SPECULAR_ERROR_INVALID_ARGUMENT;
  return guarded(context->desc.log, context->desc.logUserData, "specularCreateReflectorShape", [&] {
    if (!shape) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "shape (the output) is null");
    // Version 0.1.0's struct ended before clipPlane: read what the host has.
    checkStruct(desc, SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                offsetof(SpecularReflectorShapeDesc, clipPlane), "desc");
    SpecularReflectorShapeDesc d{};
    std::memcpy(&d, desc, std::min<size_t>(desc->structSize, sizeof(d)));
    auto s = std::make_unique<SpecularReflectorShape_T>();
    s->owner = context;
    try {
      buildShape(*context, d, *s);
    } catch (...) {
      if (s->cube.image.image) destroyReflectorCubeMap(context->gpu.device, s->cube);
      throw;
    }
    *shape = s.get();
    context->shapes.push_back(std::move(s));
  });
}

void specularDestroyReflectorShape(SpecularContext context, SpecularReflectorShape shape) {
  if (!context || !shape || shape->owner != context || shape->destroyed) return;
  shape->destroyed = true;
  defer(*context, [context, shape] {
    if (shape->cube.image.image) destroyReflectorCubeMap(context->gpu.device, shape->cube);
    auto& list = context->shapes;
    list.erase(std::remove_if(list.begin(), list.end(),
                              [shape](const auto& s) { return s.get() == shape; }),
               list.end());
  });
}

}  // extern "C"

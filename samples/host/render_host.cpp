#include "samples/host/render_host.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/scene/camera.h"
#include "reflection/shape/ellipsoid_transform.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::host {
namespace {

// The module's log lines, kept for the exception that reports a failed call
// (a host's own logger would go here).
struct LogCapture {
  std::mutex mutex;
  std::string last;
};
LogCapture& logCapture() {
  static LogCapture capture;
  return capture;
}
void captureLog(SpecularLogLevel, const char* message, void*) {
  std::lock_guard lock(logCapture().mutex);
  logCapture().last = message;
}

void check(SpecularResult result, const std::string& call) {
  if (result == SPECULAR_SUCCESS) return;
  std::string line;
  {
    std::lock_guard lock(logCapture().mutex);
    line = logCapture().last;
  }
  fail(call, std::string(specularResultName(result)) + (line.empty() ? "" : " (" + line + ")"));
}

SpecularMaterial material(const render::GpuScene& gpuScene, uint32_t index) {
  SpecularMaterial out{};
  for (int c = 0; c < 3; ++c) {
    out.baseColor[c] = gpuScene.materialData.at(index).baseColorFactor[c];
    out.emissive[c] = gpuScene.materialData[index].emissive[c];
  }
  out.baseColor[3] = 1.0f;
  out.metallic = gpuScene.materialData[index].metallic;
  out.roughness = gpuScene.materialData[index].roughness;
  out.baseColorView = render::baseColorView(gpuScene, index);
  out.baseColorSampler = gpuScene.textureSampler;
  return out;
}

// The centre of the mesh's box and the farthest vertex from it.
void storeBoundingSphere(const scene::Mesh& mesh, SpecularMeshDesc& desc) {
  if (mesh.vertices.empty()) return;
  glm::vec3 lo(mesh.vertices[0].position), hi = lo;
  for (const scene::Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const glm::vec3 center = 0.5f * (lo + hi);
  float radius = 0.0f;
  for (const scene::Vertex& v : mesh.vertices) radius = std::max(radius, glm::length(v.position - center));
  for (int i = 0; i < 3; ++i) desc.boundsCenter[i] = center[i];
  desc.boundsRadius = radius * (1.0f + 1e-5f);  // float rounding of the lengths
}

SpecularMesh registerMesh(SpecularContext context, const render::GpuScene& gpuScene,
                          const render::MeshRange& range, const scene::Mesh& sceneMesh) {
  SpecularMeshDesc desc{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(SpecularMeshDesc)};
  desc.firstVertex = range.firstVertex;
  desc.vertexCount = range.vertexCount;
  desc.positions = {gpuScene.positions.buffer, 0, sizeof(glm::vec4), VK_FORMAT_R32G32B32A32_SFLOAT};
  desc.normals = {gpuScene.attributes.buffer, offsetof(gpu_shared::VertexAttributes, normal),
                  sizeof(gpu_shared::VertexAttributes), VK_FORMAT_R32G32B32A32_SFLOAT};
  desc.uvs = {gpuScene.attributes.buffer, offsetof(gpu_shared::VertexAttributes, uv),
              sizeof(gpu_shared::VertexAttributes), VK_FORMAT_R32G32_SFLOAT};
  desc.indexBuffer = gpuScene.indices.buffer;
  desc.indexOffset = VkDeviceSize(range.firstIndex) * sizeof(uint32_t);
  desc.indexType = VK_INDEX_TYPE_UINT32;
  desc.indexCount = range.indexCount;
  desc.closed = range.closed ? VK_TRUE : VK_FALSE;
  storeBoundingSphere(sceneMesh, desc);
  SpecularMesh mesh = nullptr;
  check(specularCreateMesh(context, &desc, &mesh), "specularCreateMesh");
  return mesh;
}

// The setup of a reflector the scene marks, without the CPU cube map the
// module builds itself on the GPU: an analytic one clipped to its mesh's
// bounds (an open bowl), a mesh one around its centre O.
reflection::ReflectorSetup defaultSetup(const scene::Scene& scene,
                                        const reflection::ReflectorSurface& surface) {
  reflection::ReflectorModel model;
  if (surface.shape == scene::ReflectorShape::Mesh) {
    model.evaluation = reflection::ReflectorEvaluation::CubeMap;
    model.origin = surface.center;
  } else {
    model = reflection::analyticReflector(surface.ellipsoid, surface.center);
  }
  return reflection::reflectorSetup(scene, surface, std::move(model));
}

// The reflector's shape in its instance's own space.
SpecularReflectorShape createShape(const gpu::Context& ctx, VkCommandPool pool,
                                   SpecularContext context, const scene::Scene& scene,
                                   const reflection::ReflectorSetup& setup, SpecularMesh mesh,
                                   uint32_t cubeFaceSize) {
  const reflection::ReflectorModel& model = setup.model;
  const glm::mat4& toWorld = scene.instances[setup.surface.instance].transform;
  const glm::mat4 toObject = glm::inverse(toWorld);
  // A shape the module refuses (not star-shaped, say) is the scene's instance's fault.
  const std::string& reflectorName = scene.instances[setup.surface.instance].name;
  SpecularReflectorShapeDesc desc{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                                  sizeof(SpecularReflectorShapeDesc)};
  const glm::vec3 origin = glm::vec3(toObject * glm::vec4(model.origin, 1.0f));
  std::memcpy(desc.origin, glm::value_ptr(origin), sizeof(desc.origin));
  desc.concave = model.side == reflection::MirrorSide::Inside ? VK_TRUE : VK_FALSE;
  SpecularReflectorShape shape = nullptr;
  if (model.evaluation != reflection::ReflectorEvaluation::CubeMap) {
    const reflection::Ellipsoid own = reflection::transformEllipsoid(model.ellipsoid, toObject);
    desc.kind = SPECULAR_REFLECTOR_ELLIPSOID;
    std::memcpy(desc.center, glm::value_ptr(own.center), sizeof(desc.center));
    std::memcpy(desc.radii, glm::value_ptr(own.radii), sizeof(desc.radii));
    std::memcpy(desc.axes, glm::value_ptr(own.axes), sizeof(desc.axes));
    const glm::vec4 clip = reflection::transformClipPlane(model.clip, model.origin, toObject);
    std::memcpy(desc.clipPlane, glm::value_ptr(clip), sizeof(desc.clipPlane));
    check(specularCreateReflectorShape(context, &desc, &shape), reflectorName);
    return shape;
  }
  const scene::Mesh& m = scene.meshes[scene.instances[setup.surface.instance].mesh];
  std::vector<float> positions, normals;
  for (const scene::Vertex& v : m.vertices) {
    positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
    normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
  }
  desc.kind = SPECULAR_REFLECTOR_MESH;
  desc.mesh = mesh;
  desc.cubeFaceSize = model.cubeMap ? model.cubeMap->faceSize : cubeFaceSize;
  desc.cpuPositions = positions.data();
  desc.cpuNormals = normals.data();
  desc.cpuIndices = m.indices.data();
  SpecularResult result = SPECULAR_SUCCESS;
  gpu::submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    desc.uploadCommandBuffer = cmd;
    result = specularCreateReflectorShape(context, &desc, &shape);
  });
  check(result, reflectorName);
  return shape;
}

}  // namespace

void storeMatrix(const glm::mat4& m, float out[16]) {
  std::memcpy(out, glm::value_ptr(m), 16 * sizeof(float));
}

SpecularContextDesc contextDescOnDevice(const gpu::Context& ctx, uint32_t framesInFlight, VkFormat colorFormat,
                                        SpecularMaskSource maskSource) {
  SpecularContextDesc desc{SPECULAR_STRUCT_TYPE_CONTEXT_DESC, sizeof(SpecularContextDesc)};
  desc.headerVersion = SPECULAR_HEADER_VERSION;
  desc.instance = ctx.instance;
  desc.physicalDevice = ctx.physicalDevice;
  desc.device = ctx.device;
  desc.queueFamilyIndex = ctx.queueFamily;
  desc.getInstanceProcAddr = vkGetInstanceProcAddr;
  desc.getDeviceProcAddr = vkGetDeviceProcAddr;
  desc.framesInFlight = framesInFlight;
  desc.colorFormat = colorFormat;
  desc.maskSource = maskSource;
  return desc;
}

RenderHost createRenderHost(const gpu::Context& ctx, VkCommandPool pool,
                            const render::Renderer& renderer, const scene::Scene& scene,
                            const RenderHostOptions& options) {
  const render::GpuScene& gpuScene = *renderer.scene;
  RenderHost host;
  SpecularContextDesc desc =
      contextDescOnDevice(ctx, options.framesInFlight, options.colorFormat, options.maskSource);
  host.maskSource = options.maskSource;
  desc.solver = options.solver;
  desc.maxIterations = options.maxIterations;
  desc.tolerancePixels = options.tolerancePixels;
  if (options.shadows == RenderHostOptions::Shadows::ModulePass) {
    desc.ownShadowMapSize = renderer.shadowPass.settings.resolution;
    const glm::vec3 bounds[] = {gpuScene.boundsMin, gpuScene.boundsMax};
    std::memcpy(desc.ownShadowBounds, bounds, sizeof(desc.ownShadowBounds));
  }
  desc.edges = options.edges;
  desc.severalReflections = options.severalReflections ? VK_TRUE : VK_FALSE;
  desc.disabledSkipRules = options.disabledSkipRules;
  desc.warmStart = options.warmStart ? VK_TRUE : VK_FALSE;
  desc.reuseStaticSolutions = options.reuseStaticSolutions ? VK_TRUE : VK_FALSE;
  desc.log = captureLog;
  check(specularCreateContext(&desc, &host.context), "specularCreateContext");
  try {
    for (size_t m = 0; m < gpuScene.meshes.size(); ++m) {
      const render::MeshRange& range = gpuScene.meshes[m];
      host.meshes.push_back(range.indexCount > 0 ? registerMesh(host.context, gpuScene, range, scene.meshes.at(m))
                                                 : nullptr);
    }
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
      SpecularInstance instance{};
      instance.mesh = host.meshes[scene.instances[i].mesh];
      if (!instance.mesh)
        fail("render host", "scene instance " + std::to_string(i) + " has a mesh without triangles");
      storeMatrix(scene.instances[i].transform, instance.objectToWorld);
      instance.material = material(gpuScene, scene.instances[i].material);
      host.instances.push_back(instance);
    }
    std::vector<reflection::ReflectorSetup> setups = options.reflectors;
    if (setups.empty())
      for (const reflection::ReflectorSurface& surface : reflection::findReflectors(scene))
        setups.push_back(defaultSetup(scene, surface));
    for (const reflection::ReflectorSetup& setup : setups) {
      const uint32_t i = setup.surface.instance;
      if (i >= scene.instances.size())
        fail("reflector instance " + std::to_string(i),
             "out of range (" + std::to_string(scene.instances.size()) + " instances)");
      SpecularMesh mesh = host.meshes[scene.instances[i].mesh];
      if (!mesh) fail("reflector instance " + std::to_string(i), "has no triangles");
      host.shapes.push_back(createShape(ctx, pool, host.context, scene, setup, mesh,
                                        options.meshCubeFaceSize));
      SpecularReflector reflector{};
      reflector.shape = host.shapes.back();
      reflector.mesh = mesh;
      storeMatrix(scene.instances[i].transform, reflector.objectToWorld);
      reflector.material = host.instances[i].material;
      reflector.instance = i;
      reflector.maskId = i + 1;  // the renderer's instance ids
      host.reflectors.push_back(reflector);
    }
    static_assert(sizeof(SpecularLight) == sizeof(gpu_shared::LightData));
    host.lights.resize(gpuScene.lightData.size());
    std::memcpy(host.lights.data(), gpuScene.lightData.data(), host.lights.size() * sizeof(SpecularLight));
    const render::ShadowPlan& plan = renderer.shadowPass.plan;
    if (options.shadows != RenderHostOptions::Shadows::HostMaps) return host;  // no maps handed in
    host.lightShadows.resize(plan.lights.size());
    std::memcpy(host.lightShadows.data(), plan.lights.data(),
                host.lightShadows.size() * sizeof(SpecularLightShadow));
    for (const glm::mat4& layer : plan.layers) {
      const float* m = glm::value_ptr(layer);
      host.layerMatrices.insert(host.layerMatrices.end(), m, m + 16);
    }
  } catch (...) {
    destroyRenderHost(host);
    throw;
  }
  return host;
}

void destroyRenderHost(RenderHost& host) {
  // specularDestroyContext releases the meshes and shapes with it.
  specularDestroyContext(host.context);
  host = RenderHost{};
}

SpecularFrameDesc renderHostFrame(const RenderHost& host, const render::Renderer& renderer,
                                  const scene::Camera& camera, VkExtent2D extent,
                                  uint32_t frameSlot) {
  const float aspect = float(extent.width) / float(extent.height);
  SpecularFrameDesc frame{SPECULAR_STRUCT_TYPE_FRAME_DESC, sizeof(SpecularFrameDesc)};
  frame.frameSlot = frameSlot;
  storeMatrix(scene::viewMatrix(camera), frame.view);
  storeMatrix(scene::projectionMatrix(camera, aspect), frame.projection);
  frame.extent = extent;
  frame.instances = host.instances.data();
  frame.instanceCount = uint32_t(host.instances.size());
  frame.reflectors = host.reflectors.data();
  frame.reflectorCount = uint32_t(host.reflectors.size());
  frame.lights = host.lights.data();
  frame.lightCount = uint32_t(host.lights.size());
  frame.passRecorded = host.passRecorded;
  frame.passRecordedUserData = host.passRecordedUserData;
  if (!host.layerMatrices.empty()) {
    frame.shadows.depthArrayView = renderer.shadowPass.depth.view;
    frame.shadows.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    frame.shadows.layerCount = uint32_t(host.layerMatrices.size() / 16);
    frame.shadows.layerMatrices = host.layerMatrices.data();
    frame.shadows.lightShadows = host.lightShadows.data();
  }
  return frame;
}

void recordRenderHost(VkCommandBuffer cmd, RenderHost& host, const render::Renderer& renderer,
                      const scene::Camera& camera, const render::FrameTargets& targets,
                      uint32_t frameSlot, VkQueryPool timestamps, uint32_t firstTimestamp) {
  SpecularFrameDesc frame = renderHostFrame(host, renderer, camera, targets.extent, frameSlot);
  frame.colorImage = targets.color.image;
  frame.colorView = targets.color.view;
  frame.timestampPool = timestamps;
  frame.firstTimestamp = firstTimestamp;
  frame.verticesChanged = host.verticesChanged ? VK_TRUE : VK_FALSE;
  if (host.frameStructSize != 0) frame.structSize = host.frameStructSize;
  // The mask source becomes a texture, the colour target is handed over as
  // the table in reflections.h says, and all come back to the uses
  // frame_targets.h promises.
  const bool ids = host.maskSource == SPECULAR_MASK_SOURCE_ID_IMAGE;
  const gpu::Image& mask = ids ? targets.instanceId : targets.depthStencil;
  const gpu::ImageUse maskUse = ids ? targets.instanceIdUse : targets.depthStencilUse;
  const VkImageAspectFlags maskAspects =
      ids ? VK_IMAGE_ASPECT_COLOR_BIT : VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
  const gpu::ImageUse sampled{ids ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                  : VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
  frame.maskView = ids ? targets.instanceId.view : targets.depthStencil.depthView;
  frame.maskLayout = sampled.layout;
  const gpu::ImageUse colorUse = targets.colorUse;
  gpu::transitionImage(cmd, mask.image, maskAspects, maskUse, sampled);
  gpu::transitionImage(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT, colorUse,
                       gpu::image_use::ColorAttachment);
  check(specularRecordFrame(host.context, cmd, &frame, &host.lastStats), "specularRecordFrame");
  gpu::transitionImage(cmd, mask.image, maskAspects, sampled, maskUse);
  gpu::transitionImage(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT,
                       gpu::image_use::ColorAttachment, colorUse);
}

}  // namespace spec::host

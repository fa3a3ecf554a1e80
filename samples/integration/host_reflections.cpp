#include "samples/integration/host_reflections.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/scene/camera.h"
#include "samples/integration/moving_scene.h"

namespace spec::integration {
namespace {

void onModuleLog(SpecularLogLevel level, const char* message, void* user) {
  if (level == SPECULAR_LOG_INFO) return;
  const std::string text =
      std::string(level == SPECULAR_LOG_ERROR ? "module error: " : "module warning: ") + message;
  std::fprintf(stderr, "[host] %s\n", text.c_str());
  auto* log = static_cast<MessageLog*>(user);
  std::lock_guard lock(log->mutex);
  log->messages.push_back(text);
}

SpecularMaterial toMaterial(const scene::Material& material) {
  SpecularMaterial m{};
  std::memcpy(m.baseColor, glm::value_ptr(material.baseColorFactor), sizeof(m.baseColor));
  std::memcpy(m.emissive, glm::value_ptr(material.emissive), sizeof(m.emissive));
  m.metallic = material.metallic;
  m.roughness = material.roughness;
  return m;
}

SpecularLight toLight(const scene::Light& light) {
  SpecularLight l{};
  std::memcpy(l.position, glm::value_ptr(light.position), sizeof(l.position));
  l.type = light.type == scene::LightType::Directional ? float(SPECULAR_LIGHT_DIRECTIONAL)
           : light.type == scene::LightType::Spot      ? float(SPECULAR_LIGHT_SPOT)
                                                       : float(SPECULAR_LIGHT_POINT);
  const glm::vec3 direction = glm::normalize(light.direction);
  std::memcpy(l.direction, glm::value_ptr(direction), sizeof(l.direction));
  l.range = light.range;
  std::memcpy(l.color, glm::value_ptr(light.color), sizeof(l.color));
  l.intensity = light.intensity;
  l.cosOuterCone = std::cos(light.outerConeAngle);
  l.cosInnerCone = std::cos(light.innerConeAngle);
  return l;
}

void copyMatrix(float (&out)[16], const glm::mat4& m) {
  std::memcpy(out, glm::value_ptr(m), sizeof(out));  // column-major, as the header wants
}

}  // namespace

void checkSpecular(SpecularResult result, const char* call) {
  if (result != SPECULAR_SUCCESS)
    throw std::runtime_error(std::string(call) + ": " + specularResultName(result));
}

DeviceFilter reflectionDeviceFilter(VkInstance instance) {
  return [instance](VkPhysicalDevice device, DeviceFeatures& features, std::string& why) {
    SpecularRequirements requirements{SPECULAR_STRUCT_TYPE_REQUIREMENTS, sizeof(requirements)};
    requirements.colorFormat = kHostColorFormat;
    requirements.maskDepthFormat = kHostDepthFormat;
    checkSpecular(specularQueryRequirements(instance, device, vkGetInstanceProcAddr, &requirements),
                  "specularQueryRequirements");
    if (!requirements.supported) {
      why = std::string("the reflection module: ") + requirements.reason;
      return false;
    }
    if (!hostOwnFeatures(device, features, why)) return false;
    checkSpecular(specularEnableRequiredFeatures(&features.core, &features.v12, &features.v13),
                  "specularEnableRequiredFeatures");
    return true;
  };
}

HostReflections createHostReflections(const HostVulkan& vk, const HostGeometry& geometry,
                                      uint32_t framesInFlight, MessageLog& log,
                                      PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                      PFN_vkGetDeviceProcAddr getDeviceProcAddr) {
  SpecularContextDesc desc{SPECULAR_STRUCT_TYPE_CONTEXT_DESC, sizeof(desc)};
  desc.headerVersion = SPECULAR_HEADER_VERSION;
  desc.instance = vk.instance;
  desc.physicalDevice = vk.physicalDevice;
  desc.device = vk.device;
  desc.queueFamilyIndex = vk.queueFamily;
  desc.getInstanceProcAddr = getInstanceProcAddr ? getInstanceProcAddr : vkGetInstanceProcAddr;
  desc.getDeviceProcAddr = getDeviceProcAddr ? getDeviceProcAddr : vkGetDeviceProcAddr;
  desc.framesInFlight = framesInFlight;
  desc.colorFormat = kHostColorFormat;
  desc.maskSource = SPECULAR_MASK_SOURCE_DEPTH;  // every host has its depth buffer
  desc.log = onModuleLog;
  desc.logUserData = &log;
  HostReflections reflections;
  reflections.device = vk.device;
  const VkPipelineCacheCreateInfo cacheInfo{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  check(vkCreatePipelineCache(vk.device, &cacheInfo, nullptr, &reflections.pipelineCache),
        "vkCreatePipelineCache");
  desc.pipelineCache = reflections.pipelineCache;
  try {
    checkSpecular(specularCreateContext(&desc, &reflections.context), "specularCreateContext");
    for (uint32_t m = 0; m < geometry.meshes.size(); ++m) {
      const HostMeshRange& range = geometry.meshes[m];
      SpecularMeshDesc mesh{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(mesh)};
      // The host's interleaved layout as two streams; the mesh's vertices
      // start at its byte offset, so its indices (from 0) need no firstVertex.
      mesh.vertexCount = range.vertexCount;
      mesh.positions = {geometry.vertices.buffer, range.vertexOffset + offsetof(HostVertex, position),
                        sizeof(HostVertex), VK_FORMAT_R32G32B32_SFLOAT};
      mesh.normals = {geometry.vertices.buffer, range.vertexOffset + offsetof(HostVertex, normal),
                      sizeof(HostVertex), VK_FORMAT_R32G32B32_SFLOAT};
      mesh.indexBuffer = geometry.indices.buffer;
      mesh.indexOffset = range.indexOffset;
      mesh.indexType = VK_INDEX_TYPE_UINT16;
      mesh.indexCount = range.indexCount;
      mesh.closed = m == kGroundMesh ? VK_FALSE : VK_TRUE;
      SpecularMesh handle = nullptr;
      checkSpecular(specularCreateMesh(reflections.context, &mesh, &handle), "specularCreateMesh");
      reflections.meshes.push_back(handle);
    }
    // The mirror in its own space: a sphere about its origin. Its instance's
    // transform (translation, rotation, uneven scale) makes it the moving
    // ellipsoid each frame, at no cost.
    SpecularReflectorShapeDesc shape{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC, sizeof(shape)};
    shape.kind = SPECULAR_REFLECTOR_SPHERE;
    shape.radii[0] = kMirrorRadius;
    checkSpecular(specularCreateReflectorShape(reflections.context, &shape, &reflections.mirror),
                  "specularCreateReflectorShape");
  } catch (...) {
    destroyHostReflections(reflections);
    throw;
  }
  return reflections;
}

void destroyHostReflections(HostReflections& reflections) {
  specularDestroyContext(reflections.context);  // and its meshes and shapes
  if (reflections.pipelineCache)
    vkDestroyPipelineCache(reflections.device, reflections.pipelineCache, nullptr);
  reflections = HostReflections{};
}

void recordHostReflections(VkCommandBuffer cmd, const HostReflections& reflections,
                           const scene::Scene& scene, const FrameSlot& slot, uint32_t slotIndex,
                           VkExtent2D extent, const std::vector<glm::mat4>& shadowMatrices,
                           const std::vector<float>& shadowTexelSizes) {
  const scene::Camera& camera = scene.cameras.at(0);
  std::vector<SpecularInstance> instances;
  for (const scene::Instance& instance : scene.instances) {
    SpecularInstance i{};
    i.mesh = reflections.meshes.at(instance.mesh);
    copyMatrix(i.objectToWorld, instance.transform);
    i.material = toMaterial(scene.materials.at(instance.material));
    instances.push_back(i);
  }
  const scene::Instance& mirror = scene.instances.at(kReflectorInstance);
  SpecularReflector reflector{};
  reflector.shape = reflections.mirror;
  reflector.mesh = reflections.meshes.at(mirror.mesh);
  copyMatrix(reflector.objectToWorld, mirror.transform);
  reflector.material = toMaterial(scene.materials.at(mirror.material));
  reflector.instance = kReflectorInstance;
  std::vector<SpecularLight> lights;
  for (const scene::Light& light : scene.lights) lights.push_back(toLight(light));

  SpecularFrameDesc frame{SPECULAR_STRUCT_TYPE_FRAME_DESC, sizeof(frame)};
  frame.frameSlot = slotIndex;
  copyMatrix(frame.view, scene::viewMatrix(camera));
  copyMatrix(frame.projection,
             scene::projectionMatrix(camera, float(extent.width) / float(extent.height)));
  frame.extent = extent;
  frame.colorImage = slot.color.image;
  frame.colorView = slot.color.view;
  frame.maskView = slot.depth.view;
  frame.maskLayout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  frame.instances = instances.data();
  frame.instanceCount = uint32_t(instances.size());
  frame.reflectors = &reflector;
  frame.reflectorCount = 1;
  frame.lights = lights.data();
  frame.lightCount = uint32_t(lights.size());
  // The host's shadow map: one orthographic layer per light, filtered by the
  // module's own PCF (3x3 texels), the receiver moved one texel along its normal.
  std::vector<SpecularLightShadow> lightShadows;
  for (uint32_t l = 0; l < lights.size(); ++l) {
    SpecularLightShadow shadow{};
    shadow.firstLayer = l;
    shadow.layerCount = 1;
    shadow.filterRadius = 1;
    shadow.perspective = 0;
    shadow.texelSize = shadowTexelSizes.at(l);
    shadow.normalOffsetTexels = 1.0f;
    lightShadows.push_back(shadow);
  }
  frame.shadows.depthArrayView = slot.shadow.view;
  frame.shadows.layout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  frame.shadows.layerCount = uint32_t(shadowMatrices.size());
  frame.shadows.layerMatrices = glm::value_ptr(shadowMatrices.front());
  frame.shadows.lightShadows = lightShadows.data();
  checkSpecular(specularRecordFrame(reflections.context, cmd, &frame, nullptr),
                "specularRecordFrame");
}

}  // namespace spec::integration

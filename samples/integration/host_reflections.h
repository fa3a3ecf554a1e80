#pragma once
// The reflection module in the host, through its public C API
// (specular/reflections.h) and nothing else: the requirements query while the
// host picks its device, the context on the host's device, the host's meshes
// registered by reference, and each frame's instances, reflector and lights.
#include <cstdint>
#include <vector>

#include <specular/reflections.h>

#include "engine/scene/scene.h"
#include "samples/integration/host_frames.h"

namespace spec::integration {

// Throws std::runtime_error naming the call and the result unless SPECULAR_SUCCESS.
void checkSpecular(SpecularResult result, const char* call);

// A device filter for createHostDevice: the module's requirements (asked of
// specularQueryRequirements, with the host's formats) plus the host's own
// (dynamic rendering, synchronization2).
DeviceFilter reflectionDeviceFilter(VkInstance instance);

struct HostReflections {
  VkDevice device = VK_NULL_HANDLE;
  // The host's pipeline cache, which the module creates all its pipelines through.
  VkPipelineCache pipelineCache = VK_NULL_HANDLE;
  SpecularContext context = nullptr;
  std::vector<SpecularMesh> meshes;  // one per host mesh, same order
  SpecularReflectorShape mirror = nullptr;
};

// `log` gets the module's warnings and errors (it must outlive the context).
// The module loads its functions through getInstanceProcAddr /
// getDeviceProcAddr (null: the loader's).
HostReflections createHostReflections(const HostVulkan& vk, const HostGeometry& geometry,
                                      uint32_t framesInFlight, MessageLog& log,
                                      PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr,
                                      PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr);
// After the GPU finished every frame (destroyHostFrames waits for them).
void destroyHostReflections(HostReflections& reflections);

// Records the method for `scene` (this frame's transforms) into `cmd`, onto
// the slot's colour target, with its depth as the reflector mask and its
// shadow map (layer l for light l, drawn with shadowMatrices[l]) for the
// reflected scene.
void recordHostReflections(VkCommandBuffer cmd, const HostReflections& reflections,
                           const scene::Scene& scene, const FrameSlot& slot, uint32_t slotIndex,
                           VkExtent2D extent, const std::vector<glm::mat4>& shadowMatrices,
                           const std::vector<float>& shadowTexelSizes);

}  // namespace spec::integration

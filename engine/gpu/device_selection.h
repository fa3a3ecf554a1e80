#pragma once
// Which physical device and queue family a Context uses, and the features it
// enables on them. Internal to createContext; separate because the rules (what
// the project requires, what it takes when present) deserve one place.
#include <cstdint>
#include <string>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct DeviceChoice {
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  uint32_t index = 0;        // in vkEnumeratePhysicalDevices order
  uint32_t queueFamily = 0;  // graphics + compute
};

// Empty when `device` has everything the project's passes use (Vulkan 1.3,
// dynamicRendering, synchronization2, maintenance4, drawIndirectFirstInstance,
// the format features of requiredFormatFeatures, and a graphics+compute queue
// family, whose index goes to *queueFamily); otherwise what is missing, e.g.
// "no synchronization2". Nothing unused is asked for: no vertex or fragment
// stage writes a buffer, and every indirect draw has drawCount 1.
std::string unsuitableReason(VkPhysicalDevice device, uint32_t* queueFamily);

// Empty when the formats the passes render to and sample have the features
// they rely on (optimal tiling): RGBA32F colour targets with blending (the
// reflections are added onto engine/render's RGBA32F target) and linear
// filtering (cube maps, mesh reflector cube maps), D32_SFLOAT_S8_UINT as a
// depth-stencil attachment, D32_SFLOAT attachment + sampled with depth
// comparison (shadow maps; a comparison sampler needs that, not linear
// filtering); otherwise the first missing one.
std::string missingFormatFeature(VkPhysicalDevice device);

// The device at `requestedIndex` (>= 0), else at env SPECULAR_DEVICE when set,
// else the first suitable one. Throws spec::Error naming the index source
// (`requestedName` for requestedIndex) for a bad or unsuitable index, and
// listing the devices when none is suitable.
DeviceChoice selectPhysicalDevice(VkInstance instance, int requestedIndex, const std::string& requestedName);

// The features the project enables: every required one, plus
// samplerAnisotropy when present. Filled in place because of the pNext chain.
struct EnabledFeatures {
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};

  EnabledFeatures() = default;
  EnabledFeatures(const EnabledFeatures&) = delete;  // features2.pNext points into this object
  EnabledFeatures& operator=(const EnabledFeatures&) = delete;
};
void chooseFeatures(VkPhysicalDevice device, EnabledFeatures& enabled);

}  // namespace spec::gpu

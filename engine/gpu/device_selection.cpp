#include "engine/gpu/device_selection.h"

#include <cerrno>
#include <cstdlib>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/check.h"

namespace spec::gpu {
namespace {

struct SupportedFeatures {
  VkPhysicalDeviceVulkan13Features vulkan13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
};

// Only valid on a Vulkan 1.3 device (the 1.3 feature struct is unknown before).
void querySupported(VkPhysicalDevice device, SupportedFeatures& supported) {
  supported.features2.pNext = &supported.vulkan13;
  vkGetPhysicalDeviceFeatures2(device, &supported.features2);
}

std::string deviceName(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  return properties.deviceName;
}

// -1 when unset; the parsed index otherwise.
int deviceIndexFromEnvironment() {
  const char* text = std::getenv("SPECULAR_DEVICE");
  if (!text || !*text) return -1;
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (*end != '\0' || errno != 0 || value < 0 || value > 1'000'000)
    fail("SPECULAR_DEVICE", "'" + std::string(text) + "' is not a device index (0, 1, ...)");
  return int(value);
}

std::string deviceList(const std::vector<VkPhysicalDevice>& devices) {
  std::string list;
  for (size_t i = 0; i < devices.size(); ++i) {
    if (i) list += ", ";
    list += std::to_string(i) + " '" + deviceName(devices[i]) + "'";
  }
  return list.empty() ? "none" : list;
}

}  // namespace

std::string missingFormatFeature(VkPhysicalDevice device) {
  const struct {
    VkFormat format;
    const char* name;
    VkFormatFeatureFlags2 needed;
  } formats[] = {
      {VK_FORMAT_R32G32B32A32_SFLOAT, "R32G32B32A32_SFLOAT",
       VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BLEND_BIT |
           VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT},
      {VK_FORMAT_D32_SFLOAT_S8_UINT, "D32_SFLOAT_S8_UINT",
       VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT},
      {VK_FORMAT_D32_SFLOAT, "D32_SFLOAT",
       VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT |
           VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT},
  };
  for (const auto& f : formats) {
    VkFormatProperties3 properties3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
    VkFormatProperties2 properties{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &properties3};
    vkGetPhysicalDeviceFormatProperties2(device, f.format, &properties);
    const VkFormatFeatureFlags2 missing = f.needed & ~properties3.optimalTilingFeatures;
    if (missing & VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BLEND_BIT)
      return std::string("no blending on ") + f.name + " colour targets";
    if (missing & VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT)
      return std::string("no linear filtering of ") + f.name;
    if (missing & VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT)
      return std::string("no depth-comparison sampling of ") + f.name;
    if (missing) return std::string("no attachment or sampling of ") + f.name;
  }
  return {};
}

std::string unsuitableReason(VkPhysicalDevice device, uint32_t* queueFamily) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3 not supported";

  SupportedFeatures supported;
  querySupported(device, supported);
  const VkPhysicalDeviceFeatures& core = supported.features2.features;
  if (!supported.vulkan13.dynamicRendering) return "no dynamicRendering";
  if (!supported.vulkan13.synchronization2) return "no synchronization2";
  if (!supported.vulkan13.maintenance4) return "no maintenance4";
  if (!core.drawIndirectFirstInstance) return "no drawIndirectFirstInstance";
  if (std::string missing = missingFormatFeature(device); !missing.empty()) return missing;

  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & wanted) == wanted) {
      *queueFamily = i;
      return {};
    }
  }
  return "no graphics+compute queue family";
}

DeviceChoice selectPhysicalDevice(VkInstance instance, int requestedIndex, const std::string& requestedName) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
  std::vector<VkPhysicalDevice> devices(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));

  std::string source = requestedName;
  int index = requestedIndex;
  if (index < 0) {
    index = deviceIndexFromEnvironment();
    source = "SPECULAR_DEVICE";
  }

  DeviceChoice choice;
  if (index >= 0) {
    if (size_t(index) >= devices.size())
      fail(source, "device index " + std::to_string(index) + " is out of range (devices: " +
                       deviceList(devices) + ")");
    const std::string reason = unsuitableReason(devices[index], &choice.queueFamily);
    if (!reason.empty())
      fail(source, "device " + std::to_string(index) + " '" + deviceName(devices[index]) +
                       "' is unsuitable: " + reason);
    choice.physicalDevice = devices[index];
    choice.index = uint32_t(index);
    return choice;
  }

  std::string reasons;
  for (uint32_t i = 0; i < count; ++i) {
    const std::string reason = unsuitableReason(devices[i], &choice.queueFamily);
    if (reason.empty()) {
      choice.physicalDevice = devices[i];
      choice.index = i;
      return choice;
    }
    reasons += (reasons.empty() ? "" : "; ") + deviceName(devices[i]) + ": " + reason;
  }
  fail("Vulkan", "no suitable device (" + (reasons.empty() ? std::string("no devices") : reasons) +
                     ")");
}

void chooseFeatures(VkPhysicalDevice device, EnabledFeatures& enabled) {
  SupportedFeatures supported;
  querySupported(device, supported);

  enabled.vulkan13.dynamicRendering = VK_TRUE;
  enabled.vulkan13.synchronization2 = VK_TRUE;
  // Mandatory in 1.3, and needed: glslang's SPIR-V 1.6 declares local sizes with LocalSizeId.
  enabled.vulkan13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures& core = enabled.features2.features;
  core.drawIndirectFirstInstance = VK_TRUE;  // the reflected scene's instance in firstInstance
  core.samplerAnisotropy = supported.features2.features.samplerAnisotropy;
  enabled.features2.pNext = &enabled.vulkan13;
}

}  // namespace spec::gpu

#include "samples/integration/host_vulkan.h"

#include <cstdio>
#include <stdexcept>

namespace spec::integration {

void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS)
    throw std::runtime_error(std::string(call) + ": failed with VkResult " +
                             std::to_string(int(result)));
}

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
  std::string text = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error: "
                                                                                 : "warning: ";
  text += data->pMessageIdName ? data->pMessageIdName : "(no id)";
  text += ": ";
  text += data->pMessage ? data->pMessage : "";
  std::fprintf(stderr, "[host vulkan] %s\n", text.c_str());
  auto* log = static_cast<MessageLog*>(user);
  std::lock_guard lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;
}

bool graphicsComputeFamily(VkPhysicalDevice device, uint32_t& family) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & wanted) == wanted) {
      family = i;
      return true;
    }
  }
  return false;
}

}  // namespace

void createHostInstance(HostVulkan& vk, bool validation, MessageLog& log) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "specular integration host";
  app.apiVersion = VK_API_VERSION_1_3;

  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                              VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
  // Synchronization validation too: a missing barrier between the host's
  // passes and the module's is a message, not a flicker on some GPU.
  const VkValidationFeatureEnableEXT syncValidation =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &syncValidation;
  VkDebugUtilsMessengerCreateInfoEXT messenger{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = onMessage;
  messenger.pUserData = &log;
  features.pNext = &messenger;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validation) {
    info.pNext = &features;
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &layer;
    info.enabledExtensionCount = 2;
    info.ppEnabledExtensionNames = extensions;
  }
  check(vkCreateInstance(&info, nullptr, &vk.instance),
        validation ? "vkCreateInstance (with VK_LAYER_KHRONOS_validation)" : "vkCreateInstance");
  if (!validation) return;
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk.instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT: not available");
  check(create(vk.instance, &messenger, nullptr, &vk.messenger), "vkCreateDebugUtilsMessengerEXT");
}

bool hostOwnFeatures(VkPhysicalDevice device, DeviceFeatures& features, std::string& why) {
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 available{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v13};
  vkGetPhysicalDeviceFeatures2(device, &available);
  if (!v13.dynamicRendering || !v13.synchronization2) {
    why = "the host: no dynamicRendering or synchronization2";
    return false;
  }
  features.v13.dynamicRendering = features.v13.synchronization2 = VK_TRUE;
  return true;
}

void createHostDevice(HostVulkan& vk, const DeviceFilter& filter) {
  uint32_t count = 0;
  check(vkEnumeratePhysicalDevices(vk.instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  check(vkEnumeratePhysicalDevices(vk.instance, &count, devices.data()),
        "vkEnumeratePhysicalDevices");
  DeviceFeatures features;
  std::string reasons;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(device, &properties);
    DeviceFeatures candidate;
    std::string why;
    if (!graphicsComputeFamily(device, vk.queueFamily)) why = "no graphics+compute queue";
    else if (filter(device, candidate, why)) {
      vk.physicalDevice = device;
      vk.properties = properties;
      features = candidate;
      break;
    }
    reasons += std::string("; ") + properties.deviceName + ": " + why;
  }
  if (!vk.physicalDevice)
    throw std::runtime_error("Vulkan: no device suits the host and the reflection module (" +
                             std::to_string(count) + " devices" + reasons + ")");
  vkGetPhysicalDeviceMemoryProperties(vk.physicalDevice, &vk.memory);

  features.v11.pNext = &features.v12;
  features.v12.pNext = &features.v13;
  features.v13.pNext = nullptr;
  VkPhysicalDeviceFeatures2 features2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &features.v11};
  features2.features = features.core;
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = vk.queueFamily;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features2};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = uint32_t(features.extensions.size());
  info.ppEnabledExtensionNames = features.extensions.data();
  check(vkCreateDevice(vk.physicalDevice, &info, nullptr, &vk.device), "vkCreateDevice");
  vkGetDeviceQueue(vk.device, vk.queueFamily, 0, &vk.queue);
}

void destroyHostVulkan(HostVulkan& vk) {
  if (vk.device) vkDestroyDevice(vk.device, nullptr);  // the layer reports leaks here
  if (vk.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(vk.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(vk.instance, vk.messenger, nullptr);
  }
  if (vk.instance) vkDestroyInstance(vk.instance, nullptr);
  vk = HostVulkan{};
}

}  // namespace spec::integration

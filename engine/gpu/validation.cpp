#include "engine/gpu/validation.h"

#include <cstdio>
#include <cstring>

#include "engine/gpu/check.h"
#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL recordMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                             VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data,
                                             void* userData) {
  auto* log = static_cast<ValidationLog*>(userData);
  std::string text = data->pMessageIdName ? data->pMessageIdName : "(no id)";
  text += ": ";
  text += data->pMessage ? data->pMessage : "";
  const char* label =
      severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
  std::fprintf(stderr, "[vulkan %s] %s\n", label, text.c_str());
  {
    std::lock_guard lock(log->mutex);
    log->messages.push_back({severity, std::move(text)});
  }
  return VK_FALSE;  // never abort the call: the test decides what a message means
}

}  // namespace

VkDebugUtilsMessengerCreateInfoEXT validationMessengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = recordMessage;
  info.pUserData = log;
  return info;
}

bool validationLayerAvailable() {
  loadVulkanLoader();  // callable before any context exists
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  for (const VkLayerProperties& layer : layers)
    if (std::strcmp(layer.layerName, "VK_LAYER_KHRONOS_validation") == 0) return true;
  return false;
}

}  // namespace spec::gpu

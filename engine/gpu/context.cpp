#include "engine/gpu/context.h"

#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/device_selection.h"

namespace spec::gpu {
namespace {

bool layerHasExtension(const char* layer, const char* extension) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()));
  for (const VkExtensionProperties& e : extensions)
    if (std::strcmp(e.extensionName, extension) == 0) return true;
  return false;
}

void createInstance(const ContextOptions& options, Context& ctx) {
  loadVulkanLoader();
  uint32_t loaderVersion = 0;
  VK_CHECK(vkEnumerateInstanceVersion(&loaderVersion));
  if (loaderVersion < VK_API_VERSION_1_3)
    fail("Vulkan loader", "version " + std::to_string(VK_API_VERSION_MAJOR(loaderVersion)) + "." +
                              std::to_string(VK_API_VERSION_MINOR(loaderVersion)) +
                              " is older than the 1.3 this project needs");

  const char* validationLayer = "VK_LAYER_KHRONOS_validation";
  const bool validation = options.validation || options.synchronizationValidation;
  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  if (validation) {
    if (!validationLayerAvailable())
      fail(validationLayer, "validation was requested but the layer is not installed "
                            "(Debian: vulkan-validationlayers)");
    layers.push_back(validationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    ctx.validationLog = std::make_unique<ValidationLog>();
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "specular";
  app.pEngineName = "specular";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();

  // Chained so messages from vkCreateInstance / vkDestroyInstance are caught.
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  const VkValidationFeatureEnableEXT syncValidation =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  if (validation) {
    messengerInfo = validationMessengerInfo(ctx.validationLog.get());
    info.pNext = &messengerInfo;
  }
  if (options.synchronizationValidation) {
    if (!layerHasExtension(validationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
      fail(validationLayer, "synchronization validation was requested but the layer lacks " +
                                std::string(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME));
    extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &syncValidation;
    features.pNext = info.pNext;
    info.pNext = &features;
  }
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateInstance(&info, nullptr, &ctx.instance));
  loadInstanceFunctions(ctx.instance);

  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) fail(validationLayer, "vkCreateDebugUtilsMessengerEXT is not available");
    VK_CHECK(create(ctx.instance, &messengerInfo, nullptr, &ctx.debugMessenger));
  }
}

void createDevice(Context& ctx, uint32_t queueFamily) {
  EnabledFeatures enabled;
  chooseFeatures(ctx.physicalDevice, enabled);
  ctx.samplerAnisotropy = enabled.features2.features.samplerAnisotropy == VK_TRUE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &enabled.features2;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  VK_CHECK(vkCreateDevice(ctx.physicalDevice, &info, nullptr, &ctx.device));
  vkGetDeviceQueue(ctx.device, queueFamily, 0, &ctx.queue);
  ctx.queueFamily = queueFamily;
}

// Properties every helper may need, for owned and wrapped devices alike.
void queryDeviceInfo(Context& ctx) {
  vkGetPhysicalDeviceProperties(ctx.physicalDevice, &ctx.properties);
  vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &ctx.memoryProperties);
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &count, families.data());
  if (ctx.queueFamily >= count)
    fail("queue family", std::to_string(ctx.queueFamily) + " is out of range (" +
                             std::to_string(count) + " families)");
  ctx.timestampValidBits = families[ctx.queueFamily].timestampValidBits;
}

}  // namespace

Context createContext(const ContextOptions& options) {
  Context ctx;
  try {
    createInstance(options, ctx);
    const DeviceChoice choice = selectPhysicalDevice(ctx.instance, options.deviceIndex, options.deviceIndexName);
    ctx.physicalDevice = choice.physicalDevice;
    ctx.deviceIndex = choice.index;
    ctx.queueFamily = choice.queueFamily;
    queryDeviceInfo(ctx);
    createDevice(ctx, choice.queueFamily);
  } catch (...) {
    destroyContext(ctx);  // nothing half-built may outlive the error
    throw;
  }
  const uint32_t api = ctx.properties.apiVersion;
  std::fprintf(stderr, "spec::gpu: device %u '%s', Vulkan %u.%u.%u, validation %s\n",
               ctx.deviceIndex, ctx.properties.deviceName, VK_API_VERSION_MAJOR(api),
               VK_API_VERSION_MINOR(api), VK_API_VERSION_PATCH(api),
               options.synchronizationValidation ? "on (with synchronization)"
               : options.validation              ? "on"
                                                 : "off");
  return ctx;
}

void destroyContext(Context& ctx) {
  if (ctx.ownsDevice) {
    if (ctx.device) {
      // A lost device must still be destroyed, so the result is not checked.
      (void)vkDeviceWaitIdle(ctx.device);
      vkDestroyDevice(ctx.device, nullptr);
    }
    if (ctx.debugMessenger) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroy) destroy(ctx.instance, ctx.debugMessenger, nullptr);
    }
    if (ctx.instance) vkDestroyInstance(ctx.instance, nullptr);
  }
  // The log stays: messages from the destruction itself (leaked objects) are
  // still to be read by the caller.
  ctx.device = VK_NULL_HANDLE;
  ctx.queue = VK_NULL_HANDLE;
  ctx.debugMessenger = VK_NULL_HANDLE;
  ctx.physicalDevice = VK_NULL_HANDLE;
  ctx.instance = VK_NULL_HANDLE;
}

Context wrapExternalContext(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device,
                            VkQueue queue, uint32_t queueFamily) {
  if (!instance || !physicalDevice || !device || !queue)
    fail("wrapExternalContext", "every handle must be non-null");
  Context ctx;
  ctx.ownsDevice = false;
  ctx.instance = instance;
  ctx.physicalDevice = physicalDevice;
  ctx.device = device;
  ctx.queue = queue;
  ctx.queueFamily = queueFamily;
  queryDeviceInfo(ctx);
  if (ctx.properties.apiVersion < VK_API_VERSION_1_3)
    fail("wrapExternalContext", std::string("device '") + ctx.properties.deviceName +
                                    "' does not support Vulkan 1.3");
  return ctx;
}

std::vector<ValidationMessage> validationMessages(const Context& ctx) {
  if (!ctx.validationLog) return {};
  std::lock_guard lock(ctx.validationLog->mutex);
  return ctx.validationLog->messages;
}

size_t validationMessageCount(const Context& ctx) {
  if (!ctx.validationLog) return 0;
  std::lock_guard lock(ctx.validationLog->mutex);
  return ctx.validationLog->messages.size();
}

void clearValidationMessages(const Context& ctx) {
  if (!ctx.validationLog) return;
  std::lock_guard lock(ctx.validationLog->mutex);
  ctx.validationLog->messages.clear();
}

}  // namespace spec::gpu

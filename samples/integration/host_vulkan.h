#pragma once
// The host engine's own Vulkan: instance (with the Khronos validation layer,
// synchronization validation and the host's messenger on request), physical
// device, device and one graphics+compute queue, written with raw calls as an
// engine that never heard of the reflection module would write them. The
// features to enable come from the caller (the module's requirements merged
// with the host's own).
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

namespace spec::integration {

// Runs `cleanup` when the scope ends, on every path (the host's teardown).
template <class Cleanup>
class OnExit {
 public:
  explicit OnExit(Cleanup cleanup) : cleanup_(std::move(cleanup)) {}
  ~OnExit() { cleanup_(); }
  OnExit(const OnExit&) = delete;
  OnExit& operator=(const OnExit&) = delete;

 private:
  Cleanup cleanup_;
};

// Throws std::runtime_error naming the call when `result` is not VK_SUCCESS.
void check(VkResult result, const char* call);

// Every warning and error the host's messenger sees; the layer may call it from
// any thread that makes a Vulkan call.
struct MessageLog {
  std::mutex mutex;
  std::vector<std::string> messages;
};

// The feature structs a device is created with, chained by createHostDevice.
struct DeviceFeatures {
  VkPhysicalDeviceFeatures core{};
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  std::vector<const char*> extensions;
};

struct HostVulkan {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memory{};
  uint32_t queueFamily = 0;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
};

// Vulkan 1.3 instance; with `validation`, VK_LAYER_KHRONOS_validation with
// synchronization validation and a messenger writing warnings and errors to
// `log` (chained into vkCreateInstance too, so it sees creation and
// destruction). `log` must outlive the instance.
void createHostInstance(HostVulkan& vk, bool validation, MessageLog& log);

// Says whether a physical device suits, and fills the features to enable and
// `why` (when it does not).
using DeviceFilter =
    std::function<bool(VkPhysicalDevice device, DeviceFeatures& features, std::string& why)>;

// The host's own needs (its passes use dynamic rendering and synchronization2),
// as a DeviceFilter.
bool hostOwnFeatures(VkPhysicalDevice device, DeviceFeatures& features, std::string& why);

// Creates the device on the first physical device that `filter` accepts and
// that has a queue family with graphics and compute. Throws, listing every
// device's reason, when none does.
void createHostDevice(HostVulkan& vk, const DeviceFilter& filter);

// Destroys the device (the layer reports leaked objects here), the messenger
// and the instance.
void destroyHostVulkan(HostVulkan& vk);

}  // namespace spec::integration

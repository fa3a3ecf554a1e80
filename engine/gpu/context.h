#pragma once
// The Vulkan instance, the one device and its one graphics+compute queue.
// Headless: no surface, no swapchain. A host engine that owns its own device
// wraps it with wrapExternalContext, and every helper in engine/gpu then works
// on that device unchanged.
//
// Threading: the queue is externally synchronized (Vulkan's rule); submit from
// one thread at a time.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/validation.h"

namespace spec::gpu {

class MemoryPool;

struct ContextOptions {
  bool validation = false;  // VK_LAYER_KHRONOS_validation + debug messenger
  // Also the layer's synchronization checks (implies validation).
  bool synchronizationValidation = false;
  int deviceIndex = -1;  // -1: env SPECULAR_DEVICE if set, else the first suitable device
  // What errors about deviceIndex call it: a tool names its own option.
  std::string deviceIndexName = "ContextOptions::deviceIndex";
};

struct Context {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;  // graphics + compute (+ transfer, implied)
  uint32_t queueFamily = 0;
  uint32_t deviceIndex = 0;  // index in vkEnumeratePhysicalDevices order
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memoryProperties{};
  uint32_t timestampValidBits = 0;  // of the queue family; 0: no timestamps

  // Optional features that were present and are enabled.
  bool samplerAnisotropy = false;

  VkDebugUtilsMessengerEXT debugMessenger = VK_NULL_HANDLE;
  std::unique_ptr<ValidationLog> validationLog;  // null when validation is off

  bool ownsDevice = true;  // false for wrapped host handles: destroyContext leaves them alone

  // Optional, not owned: when set, buffers and images are sub-allocated from
  // this pool instead of one allocation each (memory_pool.h).
  MemoryPool* memoryPool = nullptr;
  // Optional, not owned: the host's callbacks, passed to every vkCreate* /
  // vkDestroy* / vkAllocateMemory / vkFreeMemory the helpers make from this
  // context (the objects remember them for their destroy calls).
  const VkAllocationCallbacks* allocationCallbacks = nullptr;
};

// Creates instance, device and queue; throws spec::Error when no device fits,
// when the requested index is bad, or when validation is asked for but the
// layer is missing. Prints one line to stderr naming the device it chose.
Context createContext(const ContextOptions& options);

// Destroys what the context owns (nothing of a wrapped host device). Every
// object created on the device must be destroyed before this.
void destroyContext(Context& ctx);

// Wraps handles a host engine created, without owning them. The host must have
// enabled Vulkan 1.3 with the features that device_selection.h lists as
// required (dynamicRendering, synchronization2, maintenance4, ...) on `device`.
Context wrapExternalContext(VkInstance instance, VkPhysicalDevice physicalDevice, VkDevice device,
                            VkQueue queue, uint32_t queueFamily);

// The validation messages (warnings and errors) recorded so far, oldest first;
// empty when validation is off.
std::vector<ValidationMessage> validationMessages(const Context& ctx);
size_t validationMessageCount(const Context& ctx);
void clearValidationMessages(const Context& ctx);

}  // namespace spec::gpu

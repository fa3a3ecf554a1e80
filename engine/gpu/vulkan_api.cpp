#include "engine/gpu/vulkan_api.h"

#include "engine/base/error.h"

namespace spec::gpu {

void loadVulkanLoader() {
  // Each call re-reads the loader's entry points, so a context created after
  // a host API context that loaded through a host's getInstanceProcAddr still
  // starts from the loader's own.
  if (volkInitialize() != VK_SUCCESS)
    fail("Vulkan loader", "libvulkan.so.1 could not be opened (is libvulkan1 installed?)");
}

void loadInstanceFunctions(VkInstance instance) { volkLoadInstance(instance); }

}  // namespace spec::gpu

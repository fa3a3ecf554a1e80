#pragma once
// The one way the project reaches Vulkan: every file includes this header
// instead of <vulkan/vulkan.h>. Vulkan's functions are volk's function
// pointers (VK_NO_PROTOTYPES, no libvulkan symbol is linked), loaded either
// from the Vulkan loader (loadVulkanLoader, then loadInstanceFunctions, for
// the project's own contexts) or from a host engine's vkGetInstanceProcAddr
// (the public API's specularCreateContext).
//
// The pointers are process-wide. Device-level functions are loaded through
// vkGetInstanceProcAddr (volkLoadInstance), which gives entry points that
// dispatch on their VkDevice / VkCommandBuffer / VkQueue handle, so one set
// serves every device of every instance made through the same loader.
//
// volk's pointers carry the prototypes' names (vkCmdDispatch is a variable
// here), so code compiled against libvulkan's prototypes (samples/
// integration, the package's consumer) must not use engine/gpu in the same
// program: once volk's object is linked in, the linker binds that code's
// calls to these variables. Such hosts reach the module through its shared
// library, whose version script keeps volk's symbols local.
#ifndef VK_NO_PROTOTYPES
#define VK_NO_PROTOTYPES
#endif
#include <volk.h>

namespace spec::gpu {

// Opens the Vulkan loader (libvulkan.so.1) and loads the functions that need
// no instance. Throws spec::Error when the loader cannot be opened.
void loadVulkanLoader();

// Loads every instance- and device-level function for `instance` through the
// current vkGetInstanceProcAddr.
void loadInstanceFunctions(VkInstance instance);

}  // namespace spec::gpu

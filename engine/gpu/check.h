#pragma once
// Fatal result checking for Vulkan calls. VK_CHECK is for calls whose every
// non-success code is a bug or an unrecoverable device state; codes that are
// not errors (VK_TIMEOUT, VK_NOT_READY, VK_INCOMPLETE) are handled explicitly
// at the call site instead.
#include <string>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

// "VK_ERROR_DEVICE_LOST" and so on; "VkResult(<n>)" for codes it does not know.
std::string vkResultString(VkResult result);

// Throws spec::Error("<file>:<line>: <call> failed with <VkResult>").
[[noreturn]] void failVkCall(VkResult result, const char* call, const char* file, int line);

}  // namespace spec::gpu

#define VK_CHECK(call)                                                  \
  do {                                                                  \
    const VkResult vk_check_result_ = (call);                           \
    if (vk_check_result_ < 0)                                           \
      ::spec::gpu::failVkCall(vk_check_result_, #call, __FILE__, __LINE__); \
  } while (false)

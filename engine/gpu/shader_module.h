#pragma once
// Shader modules from the SPIR-V that the build embeds as
// `const uint32_t spv_<name>_<stage>[]` in "<name>_<stage>.spv.h".
#include <cstddef>
#include <cstdint>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

// Throws spec::Error when `bytes` is zero or not a multiple of 4, or the code
// does not start with the SPIR-V magic number.
VkShaderModule createShaderModule(VkDevice device, const uint32_t* code, size_t bytes,
                                  const VkAllocationCallbacks* callbacks = nullptr);

template <size_t N>
VkShaderModule createShaderModule(VkDevice device, const uint32_t (&code)[N],
                                  const VkAllocationCallbacks* callbacks = nullptr) {
  return createShaderModule(device, code, sizeof(code), callbacks);
}

}  // namespace spec::gpu

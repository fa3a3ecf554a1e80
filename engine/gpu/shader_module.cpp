#include "engine/gpu/shader_module.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/check.h"

namespace spec::gpu {

VkShaderModule createShaderModule(VkDevice device, const uint32_t* code, size_t bytes,
                                  const VkAllocationCallbacks* callbacks) {
  constexpr uint32_t kSpirvMagic = 0x07230203;
  if (!code || bytes == 0 || bytes % 4 != 0)
    fail("createShaderModule", "SPIR-V of " + std::to_string(bytes) +
                                   " bytes: must be a non-empty multiple of 4");
  if (code[0] != kSpirvMagic)
    fail("createShaderModule", "code does not start with the SPIR-V magic number");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &info, callbacks, &module));
  return module;
}

}  // namespace spec::gpu

#pragma once
// Samplers from a small description with the defaults this project uses most.
#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct SamplerDesc {
  VkFilter filter = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  VkSamplerAddressMode addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkBorderColor borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  float maxAnisotropy = 1.0f;  // > 1 needs Context::samplerAnisotropy
  bool compare = false;        // depth comparison (sampler2DShadow)
  VkCompareOp compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  float maxLod = VK_LOD_CLAMP_NONE;
};

VkSampler createSampler(VkDevice device, const SamplerDesc& desc = {},
                        const VkAllocationCallbacks* callbacks = nullptr);

}  // namespace spec::gpu

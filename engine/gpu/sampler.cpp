#include "engine/gpu/sampler.h"

#include "engine/gpu/check.h"

namespace spec::gpu {

VkSampler createSampler(VkDevice device, const SamplerDesc& desc,
                        const VkAllocationCallbacks* callbacks) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = desc.filter;
  info.minFilter = desc.filter;
  info.mipmapMode = desc.mipmapMode;
  info.addressModeU = desc.addressMode;
  info.addressModeV = desc.addressMode;
  info.addressModeW = desc.addressMode;
  info.anisotropyEnable = desc.maxAnisotropy > 1.0f ? VK_TRUE : VK_FALSE;
  info.maxAnisotropy = desc.maxAnisotropy;
  info.compareEnable = desc.compare ? VK_TRUE : VK_FALSE;
  info.compareOp = desc.compareOp;
  info.minLod = 0.0f;
  info.maxLod = desc.maxLod;
  info.borderColor = desc.borderColor;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(device, &info, callbacks, &sampler));
  return sampler;
}

}  // namespace spec::gpu

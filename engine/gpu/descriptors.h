#pragma once
// Classic descriptor sets with explicit binding numbers: the one binding style
// of the project (lavapipe of Debian 12 has no descriptor indexing). The
// binding numbers here must match the `layout(binding = N)` of the shaders.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct DescriptorBinding {
  uint32_t binding;
  VkDescriptorType type;
  VkShaderStageFlags stages;
  uint32_t count = 1;
};

VkDescriptorSetLayout createDescriptorSetLayout(VkDevice device,
                                                std::span<const DescriptorBinding> bindings,
                                                const VkAllocationCallbacks* callbacks = nullptr);

// A pool for `maxSets` sets holding up to `sizes` descriptors in all.
VkDescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes,
                                      const VkAllocationCallbacks* callbacks = nullptr);

// Throws spec::Error when the pool is exhausted.
VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool,
                                      VkDescriptorSetLayout layout);

// Collects writes to one set and applies them in one vkUpdateDescriptorSets:
//   DescriptorWriter(set).buffer(0, STORAGE_BUFFER, buf.buffer)
//                        .image(1, COMBINED_IMAGE_SAMPLER, view, layout, sampler)
//                        .update(device);
class DescriptorWriter {
 public:
  explicit DescriptorWriter(VkDescriptorSet set) : set_(set) {}

  DescriptorWriter& buffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                           VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE,
                           uint32_t arrayElement = 0);
  DescriptorWriter& image(uint32_t binding, VkDescriptorType type, VkImageView view,
                          VkImageLayout layout, VkSampler sampler = VK_NULL_HANDLE,
                          uint32_t arrayElement = 0);
  void update(VkDevice device) const;

 private:
  struct Write {
    uint32_t binding;
    uint32_t arrayElement;
    VkDescriptorType type;
    size_t infoIndex;  // into buffers_ or images_; pointers are taken in update()
    bool isImage;
  };
  VkDescriptorSet set_;
  std::vector<Write> writes_;
  std::vector<VkDescriptorBufferInfo> buffers_;
  std::vector<VkDescriptorImageInfo> images_;
};

}  // namespace spec::gpu

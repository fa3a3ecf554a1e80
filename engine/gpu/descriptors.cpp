#include "engine/gpu/descriptors.h"

#include "engine/base/error.h"
#include "engine/gpu/check.h"

namespace spec::gpu {

VkDescriptorSetLayout createDescriptorSetLayout(VkDevice device,
                                                std::span<const DescriptorBinding> bindings,
                                                const VkAllocationCallbacks* callbacks) {
  std::vector<VkDescriptorSetLayoutBinding> vkBindings;
  vkBindings.reserve(bindings.size());
  for (const DescriptorBinding& b : bindings)
    vkBindings.push_back({b.binding, b.type, b.count, b.stages, nullptr});
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = uint32_t(vkBindings.size());
  info.pBindings = vkBindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, callbacks, &layout));
  return layout;
}

VkDescriptorPool createDescriptorPool(VkDevice device, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes,
                                      const VkAllocationCallbacks* callbacks) {
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = maxSets;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &info, callbacks, &pool));
  return pool;
}

VkDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorPool pool,
                                      VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  const VkResult result = vkAllocateDescriptorSets(device, &info, &set);
  if (result == VK_ERROR_OUT_OF_POOL_MEMORY || result == VK_ERROR_FRAGMENTED_POOL)
    fail("allocateDescriptorSet", "the descriptor pool is exhausted (" + vkResultString(result) +
                                      ")");
  VK_CHECK(result);
  return set;
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, VkDescriptorType type,
                                           VkBuffer buffer, VkDeviceSize offset,
                                           VkDeviceSize range, uint32_t arrayElement) {
  writes_.push_back({binding, arrayElement, type, buffers_.size(), false});
  buffers_.push_back({buffer, offset, range});
  return *this;
}

DescriptorWriter& DescriptorWriter::image(uint32_t binding, VkDescriptorType type,
                                          VkImageView view, VkImageLayout layout,
                                          VkSampler sampler, uint32_t arrayElement) {
  writes_.push_back({binding, arrayElement, type, images_.size(), true});
  images_.push_back({sampler, view, layout});
  return *this;
}

void DescriptorWriter::update(VkDevice device) const {
  std::vector<VkWriteDescriptorSet> vkWrites;
  vkWrites.reserve(writes_.size());
  for (const Write& w : writes_) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = w.binding;
    write.dstArrayElement = w.arrayElement;
    write.descriptorCount = 1;
    write.descriptorType = w.type;
    if (w.isImage)
      write.pImageInfo = &images_[w.infoIndex];
    else
      write.pBufferInfo = &buffers_[w.infoIndex];
    vkWrites.push_back(write);
  }
  vkUpdateDescriptorSets(device, uint32_t(vkWrites.size()), vkWrites.data(), 0, nullptr);
}

}  // namespace spec::gpu

#pragma once
// The host's buffers and images, one allocation each (a sample host; a real
// engine sub-allocates). Buffers live in host-visible memory, device-local
// where the device has such a type, and stay mapped: the host writes its
// vertices and per-frame uniforms directly and reads frames back from them.
#include <vulkan/vulkan.h>

#include "samples/integration/host_vulkan.h"

namespace spec::integration {

struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

// Host-visible, coherent and mapped; preferably host-cached for `readback`,
// device-local otherwise (vertices, uniforms the GPU reads every frame).
HostBuffer createHostBuffer(const HostVulkan& vk, VkDeviceSize size, VkBufferUsageFlags usage,
                            bool readback);
void destroyHostBuffer(VkDevice device, HostBuffer& buffer);

struct HostImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageAspectFlags aspect = 0;
  uint32_t layers = 1;
};

// A 2D image of one mip level in device-local memory with a view of all of
// `aspect`: a 2D view when `arrayLayers` is 0, else that many layers and a
// 2D-array view.
HostImage createHostImage(const HostVulkan& vk, VkExtent2D extent, VkFormat format,
                          VkImageUsageFlags usage, VkImageAspectFlags aspect,
                          uint32_t arrayLayers = 0);

// A 2D view of one layer of `image`.
VkImageView createLayerView(VkDevice device, const HostImage& image, uint32_t layer);
void destroyHostImage(VkDevice device, HostImage& image);

}  // namespace spec::integration

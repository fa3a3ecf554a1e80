#include "samples/integration/host_memory.h"

#include <stdexcept>

namespace spec::integration {
namespace {

// The first allowed type with `required`, preferring one that also has `preferred`.
uint32_t memoryType(const HostVulkan& vk, uint32_t allowed, VkMemoryPropertyFlags required,
                    VkMemoryPropertyFlags preferred, const char* what) {
  uint32_t fallback = UINT32_MAX;
  for (uint32_t i = 0; i < vk.memory.memoryTypeCount; ++i) {
    const VkMemoryPropertyFlags flags = vk.memory.memoryTypes[i].propertyFlags;
    if (!(allowed & (1u << i)) || (flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  if (fallback == UINT32_MAX) throw std::runtime_error(std::string(what) + ": no memory type fits");
  return fallback;
}

VkDeviceMemory allocate(const HostVulkan& vk, const VkMemoryRequirements& requirements,
                        uint32_t type) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check(vkAllocateMemory(vk.device, &info, nullptr, &memory), "vkAllocateMemory");
  return memory;
}

}  // namespace

HostBuffer createHostBuffer(const HostVulkan& vk, VkDeviceSize size, VkBufferUsageFlags usage,
                            bool readback) {
  HostBuffer buffer;
  buffer.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  check(vkCreateBuffer(vk.device, &info, nullptr, &buffer.buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(vk.device, buffer.buffer, &requirements);
  const VkMemoryPropertyFlags required =
      VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  const VkMemoryPropertyFlags preferred =
      readback ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  try {
    buffer.memory = allocate(
        vk, requirements, memoryType(vk, requirements.memoryTypeBits, required, preferred, "buffer"));
    check(vkBindBufferMemory(vk.device, buffer.buffer, buffer.memory, 0), "vkBindBufferMemory");
    check(vkMapMemory(vk.device, buffer.memory, 0, VK_WHOLE_SIZE, 0, &buffer.mapped),
          "vkMapMemory");
  } catch (...) {
    destroyHostBuffer(vk.device, buffer);
    throw;
  }
  return buffer;
}

void destroyHostBuffer(VkDevice device, HostBuffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(device, buffer.buffer, nullptr);
  if (buffer.memory) vkFreeMemory(device, buffer.memory, nullptr);  // unmaps too
  buffer = HostBuffer{};
}

HostImage createHostImage(const HostVulkan& vk, VkExtent2D extent, VkFormat format,
                          VkImageUsageFlags usage, VkImageAspectFlags aspect,
                          uint32_t arrayLayers) {
  HostImage image;
  image.format = format;
  image.aspect = aspect;
  image.layers = arrayLayers == 0 ? 1 : arrayLayers;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = image.layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  check(vkCreateImage(vk.device, &info, nullptr, &image.image), "vkCreateImage");
  try {
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(vk.device, image.image, &requirements);
    image.memory = allocate(vk, requirements,
                            memoryType(vk, requirements.memoryTypeBits,
                                       VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, "image"));
    check(vkBindImageMemory(vk.device, image.image, image.memory, 0), "vkBindImageMemory");
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image.image;
    view.viewType = arrayLayers == 0 ? VK_IMAGE_VIEW_TYPE_2D : VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, image.layers};
    check(vkCreateImageView(vk.device, &view, nullptr, &image.view), "vkCreateImageView");
  } catch (...) {
    destroyHostImage(vk.device, image);
    throw;
  }
  return image;
}

VkImageView createLayerView(VkDevice device, const HostImage& image, uint32_t layer) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image.image;
  info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  info.format = image.format;
  info.subresourceRange = {image.aspect, 0, 1, layer, 1};
  VkImageView view = VK_NULL_HANDLE;
  check(vkCreateImageView(device, &info, nullptr, &view), "vkCreateImageView (one layer)");
  return view;
}

void destroyHostImage(VkDevice device, HostImage& image) {
  if (image.view) vkDestroyImageView(device, image.view, nullptr);
  if (image.image) vkDestroyImage(device, image.image, nullptr);
  if (image.memory) vkFreeMemory(device, image.memory, nullptr);
  image = HostImage{};
}

}  // namespace spec::integration

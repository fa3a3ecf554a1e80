#pragma once
// Images: 2D colour targets and textures, depth-stencil targets (with a
// depth-only view for sampling, e.g. shadow maps and back-face depth) and cube
// maps. Each image owns its memory (or a range of ctx.memoryPool) and its
// default view, created with ctx.allocationCallbacks; destroyImage frees all.
#include <cstdint>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/memory.h"

namespace spec::gpu {

struct Context;

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;       // all aspects, layers and mips (cube view for cubes)
  VkImageView depthView = VK_NULL_HANDLE;  // depth-stencil images only: the depth aspect
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  uint32_t layers = 1;  // 6 for cube maps
  uint32_t mips = 1;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;  // every aspect of the format
  MemorySource source;  // memory: its own, or a pool's range; the callbacks of its objects
};

// A 2D colour image. TRANSFER_SRC and TRANSFER_DST are added to `usage` so
// that uploadImage and readImage always work. Throws spec::Error for a zero
// extent or zero mips.
Image createImage2D(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    uint32_t mips = 1);

// A depth-stencil attachment; depth-only formats such as D32_SFLOAT work too
// (then depthView and view see the same aspect). DEPTH_STENCIL_ATTACHMENT and
// TRANSFER_SRC usage are added.
Image createDepthStencilImage(const Context& ctx, VkExtent2D extent, VkImageUsageFlags usage,
                              VkFormat format = VK_FORMAT_D32_SFLOAT_S8_UINT);

// A depth-only 2D-array image of `layers` square layers (shadow maps): view
// and depthView are the 2D-array view of every layer; per-layer attachments
// are views made with createImageView. DEPTH_STENCIL_ATTACHMENT and
// TRANSFER_SRC usage are added.
Image createDepthArrayImage(const Context& ctx, uint32_t size, uint32_t layers,
                            VkImageUsageFlags usage, VkFormat format = VK_FORMAT_D32_SFLOAT);

// A cube map: 6 square layers in +X, -X, +Y, -Y, +Z, -Z order,
// CUBE_COMPATIBLE, with a cube view. TRANSFER_SRC and TRANSFER_DST are added.
// For per-face attachments or storage access, make views with createImageView.
Image createCubeImage(const Context& ctx, uint32_t faceSize, VkFormat format,
                      VkImageUsageFlags usage, uint32_t mips = 1);

void destroyImage(VkDevice device, Image& image);

// An extra view (per cube face, 2D array view of a cube for imageStore, one
// mip, ...). The caller destroys it with vkDestroyImageView.
VkImageView createImageView(VkDevice device, VkImage image, VkImageViewType type, VkFormat format,
                            VkImageAspectFlags aspect, uint32_t baseLayer = 0,
                            uint32_t layerCount = 1, uint32_t baseMip = 0, uint32_t mipCount = 1,
                            const VkAllocationCallbacks* callbacks = nullptr);

// Bytes per texel of `aspect` of `format` as vkCmdCopyImageToBuffer packs it
// (the depth aspect of D32_SFLOAT_S8_UINT is 4, its stencil aspect 1); throws
// spec::Error for formats this project does not use.
uint32_t texelSize(VkFormat format, VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);

}  // namespace spec::gpu

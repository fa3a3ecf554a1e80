#pragma once
// Pixels in and out of colour images, through staging buffers and
// submitAndWait. Rows are tightly packed, row 0 first, layer after layer.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct Context;
struct Image;

// Fills mip 0 of every layer with `bytes` of tightly packed texels (bytes must
// be width * height * layers * texelSize), from any previous content, and
// leaves the whole image in `finalLayout`, visible to every later command.
void uploadImage(const Context& ctx, VkCommandPool pool, const Image& image, const void* pixels,
                 size_t bytes, VkImageLayout finalLayout);

// Copies mip `mip` of layer `layer` (aspect: COLOR, or DEPTH / STENCIL of a
// depth-stencil image) into a tightly packed vector, after every command
// submitted before the call. The image must be in `currentLayout` (not
// UNDEFINED) and is returned to it.
std::vector<uint8_t> readImage(const Context& ctx, VkCommandPool pool, const Image& image,
                               VkImageLayout currentLayout, uint32_t layer = 0,
                               VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT,
                               uint32_t mip = 0);

// readImage of an R32G32B32A32_SFLOAT image as floats (4 per texel).
std::vector<float> readImageRGBA32F(const Context& ctx, VkCommandPool pool, const Image& image,
                                    VkImageLayout currentLayout, uint32_t layer = 0);

}  // namespace spec::gpu

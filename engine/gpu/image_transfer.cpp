#include "engine/gpu/image_transfer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/scope_exit.h"

namespace spec::gpu {
namespace {

// Every stage and access an earlier or later submission may use the image with:
// transfers do not know the passes around them.
constexpr VkPipelineStageFlags2 kAnyStage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
constexpr VkAccessFlags2 kAnyAccess = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

VkExtent2D mipExtent(const Image& image, uint32_t mip) {
  return {std::max(1u, image.extent.width >> mip), std::max(1u, image.extent.height >> mip)};
}

}  // namespace

void uploadImage(const Context& ctx, VkCommandPool pool, const Image& image, const void* pixels,
                 size_t bytes, VkImageLayout finalLayout) {
  const size_t expected =
      size_t(image.extent.width) * image.extent.height * image.layers * texelSize(image.format);
  if (bytes != expected)
    fail("uploadImage", std::to_string(bytes) + " bytes given, the image's mip 0 holds " +
                            std::to_string(expected));
  if (finalLayout == VK_IMAGE_LAYOUT_UNDEFINED || finalLayout == VK_IMAGE_LAYOUT_PREINITIALIZED)
    fail("uploadImage", "the final layout must be a usable layout, not UNDEFINED");

  Buffer staging = createBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::Upload);
  ScopeExit freeStaging([&] { destroyBuffer(ctx.device, staging); });
  std::memcpy(staging.mapped, pixels, bytes);

  submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    // UNDEFINED discards the old content; earlier users must still be done with it.
    imageBarrier(cmd, image.image, image.aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kAnyStage, VK_ACCESS_2_MEMORY_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {image.aspect, 0, 0, image.layers};
    region.imageExtent = {image.extent.width, image.extent.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           1, &region);
    imageBarrier(cmd, image.image, image.aspect, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, finalLayout,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, kAnyStage,
                 kAnyAccess);
  });
}

std::vector<uint8_t> readImage(const Context& ctx, VkCommandPool pool, const Image& image,
                               VkImageLayout currentLayout, uint32_t layer,
                               VkImageAspectFlags aspect, uint32_t mip) {
  if (currentLayout == VK_IMAGE_LAYOUT_UNDEFINED || currentLayout == VK_IMAGE_LAYOUT_PREINITIALIZED)
    fail("readImage", "the image's current layout is UNDEFINED: it holds nothing to read");
  if (layer >= image.layers || mip >= image.mips)
    fail("readImage", "layer " + std::to_string(layer) + " mip " + std::to_string(mip) +
                          " is outside the image (" + std::to_string(image.layers) +
                          " layers, " + std::to_string(image.mips) + " mips)");
  if ((aspect & image.aspect) != aspect || std::popcount(aspect) != 1)
    fail("readImage", "aspect must be one aspect of the image");

  const VkExtent2D extent = mipExtent(image, mip);
  const size_t bytes = size_t(extent.width) * extent.height * texelSize(image.format, aspect);
  Buffer staging =
      createBuffer(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::Readback);
  ScopeExit freeStaging([&] { destroyBuffer(ctx.device, staging); });

  submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    // Both aspects of a depth-stencil image change layout together.
    imageBarrier(cmd, image.image, image.aspect, currentLayout,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kAnyStage, VK_ACCESS_2_MEMORY_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, mip, 1, layer, 1);
    VkBufferImageCopy region{};  // bufferRowLength 0: rows tightly packed
    region.imageSubresource = {aspect, mip, layer, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer,
                           1, &region);
    imageBarrier(cmd, image.image, image.aspect, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 currentLayout, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, kAnyStage,
                 kAnyAccess, mip, 1, layer, 1);
    bufferBarrier(cmd, staging.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
  });
  invalidateBuffer(ctx.device, staging);
  std::vector<uint8_t> result(bytes);
  std::memcpy(result.data(), staging.mapped, bytes);
  return result;
}

std::vector<float> readImageRGBA32F(const Context& ctx, VkCommandPool pool, const Image& image,
                                    VkImageLayout currentLayout, uint32_t layer) {
  if (image.format != VK_FORMAT_R32G32B32A32_SFLOAT)
    fail("readImageRGBA32F", "image format " + std::to_string(int(image.format)) +
                                 " is not R32G32B32A32_SFLOAT");
  const std::vector<uint8_t> bytes = readImage(ctx, pool, image, currentLayout, layer);
  std::vector<float> values(bytes.size() / sizeof(float));
  std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

}  // namespace spec::gpu

#include "engine/render/frame_readback.h"

#include <cstring>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/render/scope_guard.h"

namespace spec::render {

namespace {

void copyToBuffer(VkCommandBuffer cmd, const gpu::Image& image, const gpu::Buffer& buffer) {
  VkBufferImageCopy region{};
  region.bufferOffset = 0;
  region.bufferRowLength = 0;  // tightly packed
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.extent.width, image.extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1,
                         &region);
}

VkImageMemoryBarrier2 toTransferSource(const gpu::Image& image, gpu::ImageUse from) {
  const gpu::ImageUse to = gpu::image_use::TransferSource;
  return gpu::makeImageBarrier(image.image, VK_IMAGE_ASPECT_COLOR_BIT, from.layout, to.layout,
                               from.stage, from.access, to.stage, to.access);
}

}  // namespace

FrameReadback createFrameReadback(const gpu::Context& ctx, VkExtent2D extent) {
  const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
  FrameReadback readback;
  ScopeGuard cleanup([&] { destroyFrameReadback(ctx.device, readback); });
  readback.color = gpu::createBuffer(ctx, pixels * sizeof(glm::vec4),
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryDomain::Readback);
  readback.instanceId = gpu::createBuffer(ctx, pixels * sizeof(uint32_t),
                                          VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          gpu::MemoryDomain::Readback);
  cleanup.dismiss();
  return readback;
}

void destroyFrameReadback(VkDevice device, FrameReadback& readback) {
  gpu::destroyBuffer(device, readback.color);
  gpu::destroyBuffer(device, readback.instanceId);
}

void recordReadback(VkCommandBuffer cmd, FrameTargets& targets, const FrameReadback& readback) {
  // "frame targets: last use -> copy source".
  const VkImageMemoryBarrier2 toCopy[] = {toTransferSource(targets.color, targets.colorUse),
                                          toTransferSource(targets.instanceId, targets.instanceIdUse)};
  gpu::pipelineBarrier(cmd, {}, toCopy);
  targets.colorUse = gpu::image_use::TransferSource;
  targets.instanceIdUse = gpu::image_use::TransferSource;

  copyToBuffer(cmd, targets.color, readback.color);
  copyToBuffer(cmd, targets.instanceId, readback.instanceId);

  // "readback buffers: copy -> host reads after the fence".
  const VkBufferMemoryBarrier2 toHost[] = {
      gpu::makeBufferBarrier(readback.color.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                             VK_ACCESS_2_HOST_READ_BIT),
      gpu::makeBufferBarrier(readback.instanceId.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                             VK_ACCESS_2_HOST_READ_BIT)};
  gpu::pipelineBarrier(cmd, toHost, {});
}

image::ImageRGBA readColor(VkDevice device, const FrameReadback& readback, VkExtent2D extent) {
  gpu::invalidateBuffer(device, readback.color);
  image::ImageRGBA image(extent.width, extent.height);
  std::memcpy(image.pixels.data(), readback.color.mapped, image.pixels.size() * sizeof(glm::vec4));
  return image;
}

std::vector<uint32_t> readInstanceIds(VkDevice device, const FrameReadback& readback,
                                      VkExtent2D extent) {
  gpu::invalidateBuffer(device, readback.instanceId);
  std::vector<uint32_t> ids(size_t(extent.width) * extent.height);
  std::memcpy(ids.data(), readback.instanceId.mapped, ids.size() * sizeof(uint32_t));
  return ids;
}

}  // namespace spec::render

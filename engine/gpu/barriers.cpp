#include "engine/gpu/barriers.h"

namespace spec::gpu {

VkImageMemoryBarrier2 makeImageBarrier(VkImage image, VkImageAspectFlags aspect,
                                       VkImageLayout oldLayout, VkImageLayout newLayout,
                                       VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                       VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                                       uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                                       uint32_t layerCount) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = oldLayout;
  barrier.newLayout = newLayout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, baseMip, mipCount, baseLayer, layerCount};
  return barrier;
}

VkBufferMemoryBarrier2 makeBufferBarrier(VkBuffer buffer, VkPipelineStageFlags2 srcStage,
                                         VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                                         VkAccessFlags2 dstAccess, VkDeviceSize offset,
                                         VkDeviceSize size) {
  VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = buffer;
  barrier.offset = offset;
  barrier.size = size;
  return barrier;
}

void pipelineBarrier(VkCommandBuffer cmd, std::span<const VkBufferMemoryBarrier2> bufferBarriers,
                     std::span<const VkImageMemoryBarrier2> imageBarriers) {
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.bufferMemoryBarrierCount = uint32_t(bufferBarriers.size());
  dependency.pBufferMemoryBarriers = bufferBarriers.data();
  dependency.imageMemoryBarrierCount = uint32_t(imageBarriers.size());
  dependency.pImageMemoryBarriers = imageBarriers.data();
  vkCmdPipelineBarrier2(cmd, &dependency);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t baseMip, uint32_t mipCount,
                  uint32_t baseLayer, uint32_t layerCount) {
  const VkImageMemoryBarrier2 barrier =
      makeImageBarrier(image, aspect, oldLayout, newLayout, srcStage, srcAccess, dstStage,
                       dstAccess, baseMip, mipCount, baseLayer, layerCount);
  pipelineBarrier(cmd, {}, {&barrier, 1});
}

void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess, VkDeviceSize offset, VkDeviceSize size) {
  const VkBufferMemoryBarrier2 barrier =
      makeBufferBarrier(buffer, srcStage, srcAccess, dstStage, dstAccess, offset, size);
  pipelineBarrier(cmd, {&barrier, 1}, {});
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, ImageUse from,
                     ImageUse to, uint32_t baseMip, uint32_t mipCount, uint32_t baseLayer,
                     uint32_t layerCount) {
  imageBarrier(cmd, image, aspect, from.layout, to.layout, from.stage, from.access, to.stage,
               to.access, baseMip, mipCount, baseLayer, layerCount);
}

}  // namespace spec::gpu

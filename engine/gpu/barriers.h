#pragma once
// synchronization2 barriers with explicit stage and access masks. The
// application owns synchronization: every pass states what it last did to a
// resource (src) and what it will do next (dst). Named ImageUse constants keep
// the common cases readable without hiding the masks. Subresource arguments
// follow VkImageSubresourceRange's order: mips, then layers.
#include <cstdint>
#include <span>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

VkImageMemoryBarrier2 makeImageBarrier(VkImage image, VkImageAspectFlags aspect,
                                       VkImageLayout oldLayout, VkImageLayout newLayout,
                                       VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                       VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                                       uint32_t baseMip = 0,
                                       uint32_t mipCount = VK_REMAINING_MIP_LEVELS,
                                       uint32_t baseLayer = 0,
                                       uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);

VkBufferMemoryBarrier2 makeBufferBarrier(VkBuffer buffer, VkPipelineStageFlags2 srcStage,
                                         VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                                         VkAccessFlags2 dstAccess, VkDeviceSize offset = 0,
                                         VkDeviceSize size = VK_WHOLE_SIZE);

// One vkCmdPipelineBarrier2 for several barriers (cheaper than one each).
void pipelineBarrier(VkCommandBuffer cmd, std::span<const VkBufferMemoryBarrier2> bufferBarriers,
                     std::span<const VkImageMemoryBarrier2> imageBarriers);

// Single-barrier shorthands.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t baseMip = 0,
                  uint32_t mipCount = VK_REMAINING_MIP_LEVELS, uint32_t baseLayer = 0,
                  uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);
void bufferBarrier(VkCommandBuffer cmd, VkBuffer buffer, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                   VkAccessFlags2 dstAccess, VkDeviceSize offset = 0,
                   VkDeviceSize size = VK_WHOLE_SIZE);
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// How an image is used by a pass: the layout it must be in and the stages and
// accesses of that use. A transition goes from one use to the next.
struct ImageUse {
  VkImageLayout layout;
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
};

namespace image_use {
// Content discarded (first use of a target, or re-rendered entirely).
inline constexpr ImageUse Undefined{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_NONE,
                                    VK_ACCESS_2_NONE};
inline constexpr ImageUse ColorAttachment{
    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
inline constexpr ImageUse DepthStencilAttachment{
    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
inline constexpr ImageUse FragmentSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
inline constexpr ImageUse ComputeSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                         VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                         VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
inline constexpr ImageUse ComputeStorageWrite{VK_IMAGE_LAYOUT_GENERAL,
                                              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                              VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};
inline constexpr ImageUse TransferSource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                         VK_PIPELINE_STAGE_2_COPY_BIT,
                                         VK_ACCESS_2_TRANSFER_READ_BIT};
inline constexpr ImageUse TransferDestination{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                              VK_PIPELINE_STAGE_2_COPY_BIT |
                                                  VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                              VK_ACCESS_2_TRANSFER_WRITE_BIT};
}  // namespace image_use

// The barrier that ends `from` and starts `to` on the given subresources.
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, ImageUse from,
                     ImageUse to, uint32_t baseMip = 0,
                     uint32_t mipCount = VK_REMAINING_MIP_LEVELS, uint32_t baseLayer = 0,
                     uint32_t layerCount = VK_REMAINING_ARRAY_LAYERS);

}  // namespace spec::gpu

#pragma once
// Dynamic rendering: the one place that fills VkRenderingAttachmentInfo, and
// the beginning of a one-layer rendering with its viewport and scissor.
#include <span>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

inline VkRenderingAttachmentInfo renderingAttachment(VkImageView view, VkImageLayout layout,
                                                     VkAttachmentLoadOp load, VkClearValue clear = {},
                                                     VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_STORE) {
  VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  info.imageView = view;
  info.imageLayout = layout;
  info.loadOp = load;
  info.storeOp = store;
  info.clearValue = clear;
  return info;
}

// Begins rendering one layer over `area` of a target `extent` large, with
// `colors` (none for depth only) and the optional depth and stencil
// attachments, and sets the viewport to the whole extent and the scissor to
// `area` (dynamic state, pipeline.h).
void beginRendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& area,
                    std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo* depth,
                    const VkRenderingAttachmentInfo* stencil = nullptr);

// The same over the whole target.
inline void beginRendering(VkCommandBuffer cmd, VkExtent2D extent,
                           std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo* depth,
                           const VkRenderingAttachmentInfo* stencil = nullptr) {
  beginRendering(cmd, extent, VkRect2D{{0, 0}, extent}, colors, depth, stencil);
}

}  // namespace spec::gpu

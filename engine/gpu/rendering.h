#pragma once
// Dynamic-rendering attachments: the one place that fills VkRenderingAttachmentInfo.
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

}  // namespace spec::gpu

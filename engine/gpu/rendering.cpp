#include "engine/gpu/rendering.h"

#include "engine/gpu/pipeline.h"

namespace spec::gpu {

void beginRendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRect2D& area,
                    std::span<const VkRenderingAttachmentInfo> colors, const VkRenderingAttachmentInfo* depth,
                    const VkRenderingAttachmentInfo* stencil) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = area;
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = depth;
  rendering.pStencilAttachment = stencil;
  vkCmdBeginRendering(cmd, &rendering);
  setViewportAndScissor(cmd, extent);
  vkCmdSetScissor(cmd, 0, 1, &area);
}

}  // namespace spec::gpu

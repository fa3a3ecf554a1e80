#include "engine/gpu/pipeline.h"

#include "engine/gpu/check.h"

namespace spec::gpu {

VkPipelineLayout createPipelineLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayout> setLayouts,
                                      std::span<const VkPushConstantRange> pushConstants,
                                      const VkAllocationCallbacks* callbacks) {
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(setLayouts.size());
  info.pSetLayouts = setLayouts.data();
  info.pushConstantRangeCount = uint32_t(pushConstants.size());
  info.pPushConstantRanges = pushConstants.data();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &info, callbacks, &layout));
  return layout;
}

VkPipeline createComputePipeline(VkDevice device, VkPipelineLayout layout, VkShaderModule shader,
                                 const VkSpecializationInfo* specialization,
                                 const char* entryPoint, VkPipelineCache cache,
                                 const VkAllocationCallbacks* callbacks) {
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = shader;
  info.stage.pName = entryPoint;
  info.stage.pSpecializationInfo = specialization;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(device, cache, 1, &info, callbacks, &pipeline));
  return pipeline;
}

VkStencilOpState stencilState(VkCompareOp compareOp, VkStencilOp passOp, uint32_t reference,
                              VkStencilOp failOp, VkStencilOp depthFailOp) {
  VkStencilOpState state{};
  state.failOp = failOp;
  state.passOp = passOp;
  state.depthFailOp = depthFailOp;
  state.compareOp = compareOp;
  state.compareMask = 0xff;
  state.writeMask = 0xff;
  state.reference = reference;
  return state;
}

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace spec::gpu

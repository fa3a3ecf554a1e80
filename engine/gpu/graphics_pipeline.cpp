// createGraphicsPipeline: GraphicsPipelineDesc -> the many Vk*StateCreateInfo
// structures, for dynamic rendering (VkPipelineRenderingCreateInfo, no
// render pass).
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/pipeline.h"

namespace spec::gpu {
namespace {

void checkDesc(const GraphicsPipelineDesc& desc) {
  if (!desc.vertexShader) fail("createGraphicsPipeline", "no vertex shader");
  if (desc.colorFormats.empty() && desc.depthFormat == VK_FORMAT_UNDEFINED &&
      desc.stencilFormat == VK_FORMAT_UNDEFINED)
    fail("createGraphicsPipeline", "no colour, depth or stencil attachment format");
  for (const VkVertexInputAttributeDescription& attribute : desc.vertexAttributes) {
    bool found = false;
    for (const VkVertexInputBindingDescription& binding : desc.vertexBindings)
      found = found || binding.binding == attribute.binding;
    if (!found)
      fail("createGraphicsPipeline", "vertex attribute at location " +
                                         std::to_string(attribute.location) + " names binding " +
                                         std::to_string(attribute.binding) +
                                         ", which is not described");
  }
}

VkPipelineColorBlendAttachmentState blendState(BlendMode mode, bool colorWrite) {
  VkPipelineColorBlendAttachmentState state{};
  state.colorWriteMask = colorWrite ? VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                          VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT
                                    : 0;
  if (mode == BlendMode::Off) return state;
  state.blendEnable = VK_TRUE;
  state.colorBlendOp = VK_BLEND_OP_ADD;
  state.alphaBlendOp = VK_BLEND_OP_ADD;
  if (mode == BlendMode::Alpha) {
    state.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    state.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    state.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    state.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  } else {  // Additive
    state.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
    state.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
    state.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    state.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  }
  return state;
}

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits stageBit, VkShaderModule module,
                                      const VkSpecializationInfo* specialization) {
  VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage = stageBit;
  info.module = module;
  info.pName = "main";
  info.pSpecializationInfo = specialization;
  return info;
}

}  // namespace

VkPipeline createGraphicsPipeline(VkDevice device, VkPipelineLayout layout,
                                  const GraphicsPipelineDesc& desc,
                                  const VkAllocationCallbacks* callbacks) {
  checkDesc(desc);

  std::vector<VkPipelineShaderStageCreateInfo> stages{
      stage(VK_SHADER_STAGE_VERTEX_BIT, desc.vertexShader, desc.vertexSpecialization)};
  if (desc.fragmentShader)
    stages.push_back(
        stage(VK_SHADER_STAGE_FRAGMENT_BIT, desc.fragmentShader, desc.fragmentSpecialization));

  VkPipelineVertexInputStateCreateInfo vertexInput{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = uint32_t(desc.vertexBindings.size());
  vertexInput.pVertexBindingDescriptions = desc.vertexBindings.data();
  vertexInput.vertexAttributeDescriptionCount = uint32_t(desc.vertexAttributes.size());
  vertexInput.pVertexAttributeDescriptions = desc.vertexAttributes.data();

  VkPipelineInputAssemblyStateCreateInfo inputAssembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  inputAssembly.topology = desc.topology;

  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;  // the viewport and scissor themselves are dynamic
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = desc.polygonMode;
  raster.cullMode = desc.cullMode;
  raster.frontFace = desc.frontFace;
  raster.depthBiasEnable = desc.depthBias ? VK_TRUE : VK_FALSE;
  raster.depthBiasConstantFactor = desc.depthBiasConstant;
  raster.depthBiasSlopeFactor = desc.depthBiasSlope;
  raster.depthBiasClamp = desc.depthBiasClamp;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = desc.samples;

  VkPipelineDepthStencilStateCreateInfo depthStencil{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depthStencil.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
  depthStencil.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depthStencil.depthCompareOp = desc.depthCompare;
  depthStencil.stencilTestEnable = desc.stencilTest ? VK_TRUE : VK_FALSE;
  depthStencil.front = desc.stencilFront;
  depthStencil.back = desc.stencilBack;
  depthStencil.maxDepthBounds = 1.0f;

  const std::vector<VkPipelineColorBlendAttachmentState> attachments(
      desc.colorFormats.size(), blendState(desc.blend, desc.colorWrite));
  VkPipelineColorBlendStateCreateInfo blend{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = uint32_t(attachments.size());
  blend.pAttachments = attachments.data();

  std::vector<VkDynamicState> dynamicStates = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  if (desc.dynamicStencilReference) dynamicStates.push_back(VK_DYNAMIC_STATE_STENCIL_REFERENCE);
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = uint32_t(dynamicStates.size());
  dynamic.pDynamicStates = dynamicStates.data();

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(desc.colorFormats.size());
  rendering.pColorAttachmentFormats = desc.colorFormats.data();
  rendering.depthAttachmentFormat = desc.depthFormat;
  rendering.stencilAttachmentFormat = desc.stencilFormat;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &inputAssembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depthStencil;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(device, desc.cache, 1, &info, callbacks, &pipeline));
  return pipeline;
}

}  // namespace spec::gpu

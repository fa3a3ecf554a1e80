#include "samples/integration/host_forward.h"

#include "samples/integration/host_pipeline.h"

#include <host_forward_frag.spv.h>
#include <host_forward_vert.spv.h>

namespace spec::integration {
namespace {

struct DrawPush {
  glm::mat4 model;
  glm::vec4 baseColor;
  glm::vec4 metallicRoughness;
};

}  // namespace

HostForward createHostForward(VkDevice device, VkFormat colorFormat, VkFormat depthFormat) {
  HostForward forward;
  try {
    const VkDescriptorSetLayoutBinding bindings[2] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = 2;
    setInfo.pBindings = bindings;
    check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &forward.setLayout),
          "vkCreateDescriptorSetLayout");
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(DrawPush)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &forward.setLayout;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &forward.layout),
          "vkCreatePipelineLayout");
    HostPipelineDesc pipeline;
    pipeline.vertexCode = spv_host_forward_vert;
    pipeline.vertexBytes = sizeof(spv_host_forward_vert);
    pipeline.fragmentCode = spv_host_forward_frag;
    pipeline.fragmentBytes = sizeof(spv_host_forward_frag);
    pipeline.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(HostVertex, normal)},
                           {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(HostVertex, position)}};
    pipeline.colorFormat = colorFormat;
    pipeline.depthFormat = depthFormat;
    pipeline.name = "forward pass";
    forward.pipeline = createHostPipeline(device, forward.layout, pipeline);
  } catch (...) {
    destroyHostForward(device, forward);
    throw;
  }
  return forward;
}

void destroyHostForward(VkDevice device, HostForward& forward) {
  if (forward.pipeline) vkDestroyPipeline(device, forward.pipeline, nullptr);
  if (forward.layout) vkDestroyPipelineLayout(device, forward.layout, nullptr);
  if (forward.setLayout) vkDestroyDescriptorSetLayout(device, forward.setLayout, nullptr);
  forward = HostForward{};
}

void recordHostForward(VkCommandBuffer cmd, const HostForward& forward, VkDescriptorSet frameSet,
                       const HostGeometry& geometry, const std::vector<HostDraw>& draws,
                       VkImageView color, VkImageView depth, VkExtent2D extent) {
  VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colorAttachment.imageView = color;
  colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depthAttachment.imageView = depth;
  depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depthAttachment.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &colorAttachment;
  rendering.pDepthAttachment = &depthAttachment;
  vkCmdBeginRendering(cmd, &rendering);

  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, forward.pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, forward.layout, 0, 1, &frameSet, 0,
                          nullptr);
  for (const HostDraw& draw : draws) {
    const HostMeshRange& mesh = geometry.meshes.at(draw.mesh);
    vkCmdBindVertexBuffers(cmd, 0, 1, &geometry.vertices.buffer, &mesh.vertexOffset);
    vkCmdBindIndexBuffer(cmd, geometry.indices.buffer, mesh.indexOffset, VK_INDEX_TYPE_UINT16);
    const DrawPush push{draw.model, draw.baseColor, {draw.metallic, draw.roughness, 0.0f, 0.0f}};
    vkCmdPushConstants(cmd, forward.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                       0, sizeof(push), &push);
    vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
  }
  vkCmdEndRendering(cmd);
}

}  // namespace spec::integration

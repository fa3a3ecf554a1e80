#include "samples/integration/host_shadows.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <host_shadow_vert.spv.h>

#include "samples/integration/host_pipeline.h"
#include "samples/integration/moving_scene.h"

namespace spec::integration {

HostShadowPass createHostShadowPass(VkDevice device) {
  HostShadowPass pass;
  try {
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pass.layout),
          "vkCreatePipelineLayout");
    HostPipelineDesc pipeline;
    pipeline.vertexCode = spv_host_shadow_vert;
    pipeline.vertexBytes = sizeof(spv_host_shadow_vert);
    pipeline.attributes = {{1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(HostVertex, position)}};
    pipeline.cullMode = VK_CULL_MODE_NONE;  // the ground is open; both sides cast
    pipeline.depthBias = true;              // with the receiver's normal offset, no acne
    pipeline.depthFormat = kHostShadowFormat;
    pipeline.name = "shadow pass";
    pass.pipeline = createHostPipeline(device, pass.layout, pipeline);
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = sampler.minFilter = VK_FILTER_LINEAR;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW =
        VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    sampler.compareEnable = VK_TRUE;
    sampler.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    check(vkCreateSampler(device, &sampler, nullptr, &pass.compareSampler), "vkCreateSampler");
  } catch (...) {
    destroyHostShadowPass(device, pass);
    throw;
  }
  return pass;
}

void destroyHostShadowPass(VkDevice device, HostShadowPass& pass) {
  if (pass.compareSampler) vkDestroySampler(device, pass.compareSampler, nullptr);
  if (pass.pipeline) vkDestroyPipeline(device, pass.pipeline, nullptr);
  if (pass.layout) vkDestroyPipelineLayout(device, pass.layout, nullptr);
  pass = HostShadowPass{};
}

glm::mat4 directionalShadowMatrix(glm::vec3 direction, float& texelSize) {
  const glm::vec3 centre(0.0f, 1.0f, 0.0f);
  const float r = kSceneRadius;
  const glm::vec3 d = glm::normalize(direction);
  const glm::vec3 up = std::abs(d.y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::mat4 view = glm::lookAtRH(centre - 2.0f * r * d, centre, up);
  texelSize = 2.0f * r / float(kHostShadowResolution);
  return glm::orthoRH_ZO(-r, r, -r, r, r, 3.0f * r) * view;
}

void recordHostShadows(VkCommandBuffer cmd, const HostShadowPass& pass, const HostGeometry& geometry,
                       const scene::Scene& scene, const std::vector<glm::mat4>& matrices,
                       const std::vector<VkImageView>& layerViews) {
  const VkExtent2D extent{kHostShadowResolution, kHostShadowResolution};
  for (size_t layer = 0; layer < matrices.size(); ++layer) {
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = layerViews.at(layer);
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipeline);
    for (const scene::Instance& instance : scene.instances) {
      const HostMeshRange& mesh = geometry.meshes.at(instance.mesh);
      vkCmdBindVertexBuffers(cmd, 0, 1, &geometry.vertices.buffer, &mesh.vertexOffset);
      vkCmdBindIndexBuffer(cmd, geometry.indices.buffer, mesh.indexOffset, VK_INDEX_TYPE_UINT16);
      const glm::mat4 lightClipFromObject = matrices[layer] * instance.transform;
      vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4),
                         &lightClipFromObject);
      vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
    }
    vkCmdEndRendering(cmd);
  }
}

}  // namespace spec::integration

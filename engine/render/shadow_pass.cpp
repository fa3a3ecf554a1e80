#include "engine/render/shadow_pass.h"

#include <algorithm>
#include <array>

#include "engine/gpu/barriers.h"
#include "engine/gpu/check.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/memory.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/shader_module.h"
#include "engine/render/scope_guard.h"
#include "shadow_depth_vert.spv.h"

namespace spec::render {

namespace {

constexpr VkFormat kShadowFormat = VK_FORMAT_D32_SFLOAT;

template <typename T>
gpu::Buffer uploadStorage(const gpu::Context& ctx, VkCommandPool pool, const std::vector<T>& items) {
  const VkDeviceSize bytes = VkDeviceSize(items.size() * sizeof(T));
  gpu::Buffer buffer = gpu::createBuffer(ctx, std::max<VkDeviceSize>(bytes, 16),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                         gpu::MemoryDomain::DeviceLocal);
  if (bytes > 0) gpu::uploadToBuffer(ctx, pool, buffer, items.data(), bytes);
  return buffer;
}

}  // namespace

ShadowPass createShadowPass(const gpu::Context& ctx, VkCommandPool pool, const GpuScene& scene,
                            const ShadowSettings& settings) {
  ShadowPass pass;
  pass.settings = settings;
  pass.plan = planShadows(scene.lightData, scene.boundsMin, scene.boundsMax, settings);
  ScopeGuard cleanup([&] { destroyShadowPass(ctx.device, pass); });

  const uint32_t layers = std::max<uint32_t>(1, uint32_t(pass.plan.layers.size()));
  pass.depth = gpu::createDepthArrayImage(ctx, settings.resolution, layers,
                                          VK_IMAGE_USAGE_SAMPLED_BIT, kShadowFormat);
  for (uint32_t layer = 0; layer < layers; ++layer)
    pass.layerViews.push_back(gpu::createImageView(ctx.device, pass.depth.image,
                                                   VK_IMAGE_VIEW_TYPE_2D, kShadowFormat,
                                                   VK_IMAGE_ASPECT_DEPTH_BIT, layer, 1));

  gpu::SamplerDesc sampler;
  sampler.filter = VK_FILTER_LINEAR;  // bilinear compare: 2x2 PCF per tap
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sampler.compare = true;
  sampler.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  sampler.maxLod = 0.0f;
  pass.compareSampler = gpu::createSampler(ctx.device, sampler);

  pass.lightShadows = uploadStorage(ctx, pool, pass.plan.lights);
  pass.layerMatrices = uploadStorage(ctx, pool, pass.plan.layers);

  const gpu::DescriptorBinding binding{SPEC_SHADOW_BINDING_INSTANCES,
                                       VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                       VK_SHADER_STAGE_VERTEX_BIT};
  pass.setLayout = gpu::createDescriptorSetLayout(ctx.device, {&binding, 1});
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
  pass.descriptorPool = gpu::createDescriptorPool(ctx.device, 1, {&poolSize, 1});
  pass.set = gpu::allocateDescriptorSet(ctx.device, pass.descriptorPool, pass.setLayout);
  gpu::DescriptorWriter(pass.set)
      .buffer(SPEC_SHADOW_BINDING_INSTANCES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
              scene.instances.buffer)
      .update(ctx.device);

  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  pass.pipelineLayout = gpu::createPipelineLayout(ctx.device, {&pass.setLayout, 1}, {&push, 1});

  VkShaderModule vertex = gpu::createShaderModule(ctx.device, spv_shadow_depth_vert);
  ScopeGuard vertexGuard([&] { vkDestroyShaderModule(ctx.device, vertex, nullptr); });
  gpu::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.vertexBindings = {{0, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertexAttributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  desc.cullMode = VK_CULL_MODE_NONE;  // every triangle occludes, from both sides
  desc.depthBias = true;
  desc.depthBiasConstant = settings.depthBiasConstant;
  desc.depthBiasSlope = settings.depthBiasSlope;
  desc.depthFormat = kShadowFormat;
  pass.pipeline = gpu::createGraphicsPipeline(ctx.device, pass.pipelineLayout, desc);
  cleanup.dismiss();
  return pass;
}

void destroyShadowPass(VkDevice device, ShadowPass& pass) {
  if (pass.pipeline) vkDestroyPipeline(device, pass.pipeline, nullptr);
  if (pass.pipelineLayout) vkDestroyPipelineLayout(device, pass.pipelineLayout, nullptr);
  if (pass.descriptorPool) vkDestroyDescriptorPool(device, pass.descriptorPool, nullptr);
  if (pass.setLayout) vkDestroyDescriptorSetLayout(device, pass.setLayout, nullptr);
  if (pass.compareSampler) vkDestroySampler(device, pass.compareSampler, nullptr);
  for (VkImageView view : pass.layerViews) vkDestroyImageView(device, view, nullptr);
  pass.layerViews.clear();
  gpu::destroyImage(device, pass.depth);
  gpu::destroyBuffer(device, pass.lightShadows);
  gpu::destroyBuffer(device, pass.layerMatrices);
  pass = ShadowPass{};
}

void recordShadowPass(VkCommandBuffer cmd, const ShadowPass& pass, const GpuScene& scene) {
  // "shadow maps: discard and draw": waits for last frame's fragment reads.
  gpu::imageBarrier(cmd, pass.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                        VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);

  const VkExtent2D extent = pass.depth.extent;
  for (size_t layer = 0; layer < pass.layerViews.size(); ++layer) {
    VkClearValue farDepth{};
    farDepth.depthStencil = {1.0f, 0};
    const VkRenderingAttachmentInfo depth =
        gpu::renderingAttachment(pass.layerViews[layer], VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                 VK_ATTACHMENT_LOAD_OP_CLEAR, farDepth);
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &rendering);
    // The placeholder layer of a scene without shadowed lights is only cleared.
    if (layer < pass.plan.layers.size() && !scene.instanceData.empty()) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipeline);
      gpu::setViewportAndScissor(cmd, extent);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelineLayout, 0, 1,
                              &pass.set, 0, nullptr);
      vkCmdPushConstants(cmd, pass.pipelineLayout, VK_SHADER_STAGE_VERTEX_BIT, 0,
                         sizeof(glm::mat4), &pass.plan.layers[layer]);
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &scene.positions.buffer, &offset);
      vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      for (uint32_t i = 0; i < scene.instanceData.size(); ++i) {
        const MeshRange& mesh = scene.meshes[scene.instanceData[i].mesh];
        if (mesh.indexCount == 0) continue;
        // Vertex work of instances outside this layer (a point light's six
        // faces each see a part of the scene) is skipped.
        const WorldBounds& bounds = scene.instanceBounds[i];
        if (!boxMayReachLayer(pass.plan.layers[layer], bounds.lo, bounds.hi)) continue;
        vkCmdDrawIndexed(cmd, mesh.indexCount, 1, mesh.firstIndex, 0, i);
      }
    }
    vkCmdEndRendering(cmd);
  }

  // "shadow maps: drawn -> sampled by the forward pass".
  gpu::imageBarrier(cmd, pass.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                    VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

}  // namespace spec::render

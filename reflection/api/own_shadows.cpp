#include "reflection/api/own_shadows.h"

#include <cmath>
#include <cstring>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/shader_module.h"
#include "host_shadow_depth_vert.spv.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/frame_plan.h"
#include "shared/host_api.h"
#include "shared/shading.h"

namespace spec::reflection::api {
namespace {

constexpr VkFormat kShadowFormat = kOwnShadowFormat;
constexpr uint32_t kMinMapSize = 16;
constexpr uint32_t kMaxMapSize = 8192;

// lighting::ShadowSettings' defaults, the project's renderer's too, so its maps
// and the module's look alike: 3x3-texel PCF, bias 2 + 1.5 slope, one texel
// normal offset.
lighting::ShadowSettings settingsFor(const SpecularContextDesc& desc) {
  lighting::ShadowSettings settings;
  settings.resolution = desc.ownShadowMapSize;
  return settings;
}

glm::vec3 boundsMin(const SpecularContextDesc& d) {
  return {d.ownShadowBounds[0], d.ownShadowBounds[1], d.ownShadowBounds[2]};
}
glm::vec3 boundsMax(const SpecularContextDesc& d) {
  return {d.ownShadowBounds[3], d.ownShadowBounds[4], d.ownShadowBounds[5]};
}

}  // namespace

void checkOwnShadowOptions(const SpecularContextDesc& desc) {
  if (desc.ownShadowMapSize == 0) return;
  if (desc.ownShadowMapSize < kMinMapSize || desc.ownShadowMapSize > kMaxMapSize)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.ownShadowMapSize " + std::to_string(desc.ownShadowMapSize) + " is not in " +
                std::to_string(kMinMapSize) + ".." + std::to_string(kMaxMapSize));
  for (float v : desc.ownShadowBounds)
    if (!std::isfinite(v))
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.ownShadowBounds has a non-finite value");
  const glm::vec3 lo = boundsMin(desc), hi = boundsMax(desc);
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.ownShadowBounds: a minimum (elements 0..2) exceeds its maximum (3..5)");
  try {
    lighting::checkRenderableBounds(lo, hi);
  } catch (const Error& error) {
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, std::string("desc.ownShadowBounds: ") + error.what());
  }
}

OwnShadowPass createOwnShadowPass(const SpecularContext_T& c) {
  OwnShadowPass pass;
  if (c.desc.ownShadowMapSize == 0) return pass;
  const VkDevice device = c.gpu.device;
  const VkAllocationCallbacks* cb = c.gpu.allocationCallbacks;
  try {
    const gpu::DescriptorBinding instances{SPEC_HOST_DRAW_INSTANCES,
                                           VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                           VK_SHADER_STAGE_VERTEX_BIT};
    pass.instancesSet = gpu::createDescriptorSetLayout(device, {&instances, 1}, cb);
    const VkDescriptorSetLayout sets[] = {c.pipelines.meshSet, pass.instancesSet};
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(gpu_shared::HostDrawPush)};
    pass.layout = gpu::createPipelineLayout(device, sets, {&push, 1}, cb);
    const VkShaderModule vertex = gpu::createShaderModule(device, spv_host_shadow_depth_vert, cb);
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = vertex;
    desc.cullMode = VK_CULL_MODE_NONE;  // every triangle occludes, from both sides
    const lighting::ShadowSettings settings = settingsFor(c.desc);
    desc.depthBias = true;
    desc.depthBiasConstant = settings.depthBiasConstant;
    desc.depthBiasSlope = settings.depthBiasSlope;
    desc.depthFormat = kShadowFormat;
    desc.cache = c.desc.pipelineCache;
    try {
      pass.pipeline = gpu::createGraphicsPipeline(device, pass.layout, desc, cb);
    } catch (...) {
      vkDestroyShaderModule(device, vertex, cb);
      throw;
    }
    vkDestroyShaderModule(device, vertex, cb);
  } catch (...) {
    destroyOwnShadowPass(device, cb, pass);
    throw;
  }
  return pass;
}

void destroyOwnShadowPass(VkDevice device, const VkAllocationCallbacks* cb, OwnShadowPass& pass) {
  if (pass.pipeline) vkDestroyPipeline(device, pass.pipeline, cb);
  if (pass.layout) vkDestroyPipelineLayout(device, pass.layout, cb);
  if (pass.instancesSet) vkDestroyDescriptorSetLayout(device, pass.instancesSet, cb);
  pass = OwnShadowPass{};
}

std::optional<OwnShadowFrame> planOwnShadows(const SpecularContext_T& c, const SpecularFrameDesc& f) {
  if (c.desc.ownShadowMapSize == 0 || f.shadows.depthArrayView || f.lightCount == 0)
    return std::nullopt;
  static_assert(sizeof(SpecularLight) == sizeof(gpu_shared::LightData));
  std::vector<gpu_shared::LightData> lights(f.lightCount);
  std::memcpy(lights.data(), f.lights, lights.size() * sizeof(SpecularLight));
  OwnShadowFrame own;
  try {
    own.plan = lighting::planShadows(lights, boundsMin(c.desc), boundsMax(c.desc), settingsFor(c.desc));
  } catch (const Error& error) {
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, std::string("frame.lights (own shadows): ") + error.what());
  }
  if (own.plan.layers.empty()) return std::nullopt;
  return own;
}

void bindOwnShadows(SpecularContext_T& c, FramePlan& plan, FrameSlot& slot) {
  OwnShadowFrame& own = *plan.ownShadows;
  OwnShadowMaps& maps = slot.ownShadows;
  const uint32_t layers = uint32_t(own.plan.layers.size());
  const uint32_t size = c.desc.ownShadowMapSize;
  if (maps.depth.image && maps.depth.layers != layers) destroyOwnShadowMaps(c.gpu, maps);
  if (!maps.depth.image) {
    const uint64_t bytes = uint64_t(size) * size * 4 * layers;
    allocating("frame slot " + std::to_string(plan.slotIndex) + "'s own shadow maps (" +
                   std::to_string(layers) + " layers of " + std::to_string(size) + "x" +
                   std::to_string(size) + " D32, " + std::to_string(bytes) + " bytes)",
               [&] {
                 maps.depth = gpu::createDepthArrayImage(c.gpu, size, layers,
                                                         VK_IMAGE_USAGE_SAMPLED_BIT, kShadowFormat);
               });
    for (uint32_t layer = 0; layer < layers; ++layer)
      maps.layerViews.push_back(gpu::createImageView(c.gpu.device, maps.depth.image,
                                                     VK_IMAGE_VIEW_TYPE_2D, kShadowFormat,
                                                     VK_IMAGE_ASPECT_DEPTH_BIT, layer, 1, 0, 1,
                                                     c.gpu.allocationCallbacks));
  }
  own.instancesSet = gpu::allocateDescriptorSet(c.gpu.device, slot.pool, c.ownShadowPass.instancesSet);
  gpu::DescriptorWriter(own.instancesSet)
      .buffer(SPEC_HOST_DRAW_INSTANCES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, slot.instances.buffer)
      .update(c.gpu.device);
}

void recordOwnShadows(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                      const FrameSlot& slot) {
  const OwnShadowFrame& own = *plan.ownShadows;
  const OwnShadowMaps& maps = slot.ownShadows;
  constexpr VkImageLayout kAttachment = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  // Discarded and redrawn: the slot's previous frame (its fragment reads) has finished.
  gpu::imageBarrier(cmd, maps.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    kAttachment, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                    gpu::image_use::DepthStencilAttachment.stage,
                    gpu::image_use::DepthStencilAttachment.access);
  const VkExtent2D extent = maps.depth.extent;
  const OwnShadowPass& pass = c.ownShadowPass;
  for (size_t layer = 0; layer < own.plan.layers.size(); ++layer) {
    VkClearValue farDepth{};
    farDepth.depthStencil = {1.0f, 0};
    const VkRenderingAttachmentInfo depth =
        gpu::renderingAttachment(maps.layerViews[layer], kAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, farDepth);
    gpu::beginRendering(cmd, extent, {}, &depth);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 1, 1,
                            &own.instancesSet, 0, nullptr);
    for (const OwnShadowFrame::Caster& caster : own.casters) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout, 0, 1,
                              &caster.meshSet, 0, nullptr);
      gpu_shared::HostDrawPush push{};
      push.viewProjection = own.plan.layers[layer];
      push.instance = caster.drawEntry;
      vkCmdPushConstants(cmd, pass.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
      vkCmdDraw(cmd, caster.mesh->desc.indexCount, 1, 0, 0);
    }
    vkCmdEndRendering(cmd);
  }
  gpu::imageBarrier(cmd, maps.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, kAttachment,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

void destroyOwnShadowMaps(const gpu::Context& ctx, OwnShadowMaps& maps) {
  for (VkImageView view : maps.layerViews) vkDestroyImageView(ctx.device, view, ctx.allocationCallbacks);
  maps.layerViews.clear();
  if (maps.depth.image) gpu::destroyImage(ctx.device, maps.depth);
  maps = OwnShadowMaps{};
}

}  // namespace spec::reflection::api

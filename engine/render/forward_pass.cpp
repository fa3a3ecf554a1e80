#include "engine/render/forward_pass.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/shader_module.h"
#include "engine/render/scope_guard.h"
#include "forward_lit_frag.spv.h"
#include "forward_lit_vert.spv.h"

namespace spec::render {

namespace {

constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkShaderStageFlags kBothStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

uint32_t variantOf(const GpuScene& scene, uint32_t instance) {
  const gpu_shared::InstanceData& data = scene.instanceData[instance];
  const bool closed = scene.meshes[data.mesh].closed;
  const bool mirrored = glm::determinant(glm::mat3(data.objectToWorld)) < 0.0f;
  return 2u * uint32_t(closed) + uint32_t(mirrored);
}

VkPipeline createVariant(VkDevice device, VkPipelineLayout layout, VkShaderModule vertex,
                         VkShaderModule fragment, uint32_t variant) {
  const bool closed = variant >= 2;
  const bool mirrored = variant % 2 == 1;
  gpu::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.vertexBindings = {{0, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
                         {1, sizeof(gpu_shared::VertexAttributes), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertexAttributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
      {1, 1, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(gpu_shared::VertexAttributes, normal))},
      {2, 1, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(gpu_shared::VertexAttributes, uv))}};
  desc.cullMode = closed ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
  // The camera's projection flips Y, which keeps counter-clockwise = front.
  desc.frontFace = mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
  desc.depthTest = true;
  desc.depthWrite = true;
  desc.depthCompare = VK_COMPARE_OP_LESS;
  desc.colorFormats = {kColorFormat, kInstanceIdFormat};
  desc.depthFormat = kDepthStencilFormat;
  desc.stencilFormat = kDepthStencilFormat;
  return gpu::createGraphicsPipeline(device, layout, desc);
}


// The write accesses of a mask: reads need only the execution dependency.
VkAccessFlags2 writesOf(VkAccessFlags2 access) {
  constexpr VkAccessFlags2 writes =
      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
      VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
      VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  return access & writes;
}

// The barrier that discards an image's content after its last use `from` and
// makes it ready for `to`.
VkImageMemoryBarrier2 discardTo(const gpu::Image& image, gpu::ImageUse from, gpu::ImageUse to) {
  return gpu::makeImageBarrier(image.image, image.aspect, VK_IMAGE_LAYOUT_UNDEFINED, to.layout,
                               from.stage, writesOf(from.access), to.stage, to.access);
}

// The draws ordered by the distance from `eye` to the far side of each
// instance's bounding sphere: near objects first, enclosing rooms last.
std::vector<ForwardDraw> frontToBack(const std::vector<ForwardDraw>& draws, const GpuScene& scene,
                                     glm::vec3 eye) {
  std::vector<std::pair<float, ForwardDraw>> keyed;
  keyed.reserve(draws.size());
  for (const ForwardDraw& draw : draws) {
    const WorldBounds& bounds = scene.instanceBounds[draw.instance];
    const glm::vec3 centre = 0.5f * (bounds.lo + bounds.hi);
    keyed.emplace_back(glm::length(centre - eye) + 0.5f * glm::length(bounds.hi - bounds.lo), draw);
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ForwardDraw> ordered;
  ordered.reserve(draws.size());
  for (const auto& entry : keyed) ordered.push_back(entry.second);
  return ordered;
}

}  // namespace

ForwardPass createForwardPass(const gpu::Context& ctx, const GpuScene& scene,
                              const ShadowPass& shadows) {
  ForwardPass pass;
  ScopeGuard cleanup([&] { destroyForwardPass(ctx.device, pass); });
  const VkDevice device = ctx.device;

  constexpr VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  const gpu::DescriptorBinding sceneBindings[] = {
      {SPEC_FORWARD_BINDING_INSTANCES, storage, kBothStages},
      {SPEC_FORWARD_BINDING_MATERIALS, storage, kFragment},
      {SPEC_FORWARD_BINDING_LIGHTS, storage, kFragment},
      {SPEC_FORWARD_BINDING_SHADOWS, storage, kFragment},
      {SPEC_FORWARD_BINDING_SHADOW_MATRICES, storage, kFragment},
      {SPEC_FORWARD_BINDING_SHADOW_MAP, sampled, kFragment}};
  pass.sceneSetLayout = gpu::createDescriptorSetLayout(device, sceneBindings);
  const gpu::DescriptorBinding textureBinding{SPEC_FORWARD_BINDING_BASE_COLOR, sampled, kFragment};
  pass.textureSetLayout = gpu::createDescriptorSetLayout(device, {&textureBinding, 1});

  const uint32_t materialCount = uint32_t(scene.materialData.size());
  const VkDescriptorPoolSize sizes[] = {{storage, 5}, {sampled, 1 + materialCount}};
  pass.descriptorPool = gpu::createDescriptorPool(device, 1 + materialCount, sizes);
  pass.sceneSet = gpu::allocateDescriptorSet(device, pass.descriptorPool, pass.sceneSetLayout);
  gpu::DescriptorWriter(pass.sceneSet)
      .buffer(SPEC_FORWARD_BINDING_INSTANCES, storage, scene.instances.buffer)
      .buffer(SPEC_FORWARD_BINDING_MATERIALS, storage, scene.materials.buffer)
      .buffer(SPEC_FORWARD_BINDING_LIGHTS, storage, scene.lights.buffer)
      .buffer(SPEC_FORWARD_BINDING_SHADOWS, storage, shadows.lightShadows.buffer)
      .buffer(SPEC_FORWARD_BINDING_SHADOW_MATRICES, storage, shadows.layerMatrices.buffer)
      .image(SPEC_FORWARD_BINDING_SHADOW_MAP, sampled, shadows.depth.view,
             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, shadows.compareSampler)
      .update(device);
  pass.materialSets = allocateBaseColorSets(device, pass.descriptorPool, pass.textureSetLayout, scene,
                                             SPEC_FORWARD_BINDING_BASE_COLOR);

  const VkDescriptorSetLayout setLayouts[] = {pass.sceneSetLayout, pass.textureSetLayout};
  const VkPushConstantRange push{kBothStages, 0, sizeof(gpu_shared::FrameData)};
  pass.pipelineLayout = gpu::createPipelineLayout(device, setLayouts, {&push, 1});

  for (uint32_t i = 0; i < scene.instanceData.size(); ++i) {
    if (scene.meshes[scene.instanceData[i].mesh].indexCount == 0) continue;
    pass.draws.push_back({i, variantOf(scene, i), scene.instanceData[i].material});
  }

  VkShaderModule vertex = gpu::createShaderModule(device, spv_forward_lit_vert);
  ScopeGuard vertexGuard([&] { vkDestroyShaderModule(device, vertex, nullptr); });
  VkShaderModule fragment = gpu::createShaderModule(device, spv_forward_lit_frag);
  ScopeGuard fragmentGuard([&] { vkDestroyShaderModule(device, fragment, nullptr); });
  for (const ForwardDraw& draw : pass.draws) {
    if (pass.pipelines[draw.variant] == VK_NULL_HANDLE)
      pass.pipelines[draw.variant] =
          createVariant(device, pass.pipelineLayout, vertex, fragment, draw.variant);
  }
  cleanup.dismiss();
  return pass;
}

void destroyForwardPass(VkDevice device, ForwardPass& pass) {
  for (VkPipeline pipeline : pass.pipelines)
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
  if (pass.pipelineLayout) vkDestroyPipelineLayout(device, pass.pipelineLayout, nullptr);
  if (pass.descriptorPool) vkDestroyDescriptorPool(device, pass.descriptorPool, nullptr);
  if (pass.textureSetLayout) vkDestroyDescriptorSetLayout(device, pass.textureSetLayout, nullptr);
  if (pass.sceneSetLayout) vkDestroyDescriptorSetLayout(device, pass.sceneSetLayout, nullptr);
  pass = ForwardPass{};
}

bool boxMayBeVisible(const glm::mat4& viewProjection, const WorldBounds& box) {
  if (box.lo.x > box.hi.x) return false;  // an empty mesh
  const glm::mat4 t = glm::transpose(viewProjection);
  const glm::vec4 planes[] = {t[3] + t[0], t[3] - t[0], t[3] + t[1], t[3] - t[1], t[2], t[3] - t[2]};
  for (const glm::vec4& plane : planes) {
    // The box corner farthest along the plane's normal.
    const glm::vec3 corner(plane.x >= 0.0f ? box.hi.x : box.lo.x, plane.y >= 0.0f ? box.hi.y : box.lo.y,
                           plane.z >= 0.0f ? box.hi.z : box.lo.z);
    if (glm::dot(glm::vec3(plane), corner) + plane.w < 0.0f) return false;
  }
  return true;
}

uint32_t recordForwardPass(VkCommandBuffer cmd, const ForwardPass& pass, const GpuScene& scene,
                           FrameTargets& targets, const gpu_shared::FrameData& frame) {
  // "frame targets: discard -> attachments" (waits for their previous readers).
  const VkImageMemoryBarrier2 toAttachments[] = {
      discardTo(targets.color, targets.colorUse, gpu::image_use::ColorAttachment),
      discardTo(targets.instanceId, targets.instanceIdUse, gpu::image_use::ColorAttachment),
      discardTo(targets.depthStencil, targets.depthStencilUse,
                gpu::image_use::DepthStencilAttachment)};
  gpu::pipelineBarrier(cmd, {}, toAttachments);
  targets.colorUse = gpu::image_use::ColorAttachment;
  targets.instanceIdUse = gpu::image_use::ColorAttachment;
  targets.depthStencilUse = gpu::image_use::DepthStencilAttachment;

  VkClearValue black{};
  VkClearValue noInstance{};
  VkClearValue farDepth{};
  farDepth.depthStencil = {1.0f, 0};
  const VkRenderingAttachmentInfo colors[] = {
      gpu::renderingAttachment(targets.color.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                               VK_ATTACHMENT_LOAD_OP_CLEAR, black),
      gpu::renderingAttachment(targets.instanceId.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                               VK_ATTACHMENT_LOAD_OP_CLEAR, noInstance)};
  const VkRenderingAttachmentInfo depthStencil =
      gpu::renderingAttachment(targets.depthStencil.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                               VK_ATTACHMENT_LOAD_OP_CLEAR, farDepth);
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, targets.extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 2;
  rendering.pColorAttachments = colors;
  rendering.pDepthAttachment = &depthStencil;
  rendering.pStencilAttachment = &depthStencil;
  vkCmdBeginRendering(cmd, &rendering);

  uint32_t drawn = 0;
  if (!pass.draws.empty()) {
    gpu::setViewportAndScissor(cmd, targets.extent);
    vkCmdPushConstants(cmd, pass.pipelineLayout, kBothStages, 0, sizeof(frame), &frame);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelineLayout, 0, 1,
                            &pass.sceneSet, 0, nullptr);
    const VkBuffer streams[] = {scene.positions.buffer, scene.attributes.buffer};
    const VkDeviceSize offsets[] = {0, 0};
    vkCmdBindVertexBuffers(cmd, 0, 2, streams, offsets);
    vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    uint32_t boundVariant = ~0u, boundMaterial = ~0u;
    for (const ForwardDraw& draw : frontToBack(pass.draws, scene, glm::vec3(frame.eye))) {
      if (pass.cullOutsideView && !boxMayBeVisible(frame.viewProjection, scene.instanceBounds[draw.instance]))
        continue;
      ++drawn;
      if (draw.variant != boundVariant) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelines[draw.variant]);
        boundVariant = draw.variant;
      }
      if (draw.material != boundMaterial) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.pipelineLayout, 1, 1,
                                &pass.materialSets[draw.material], 0, nullptr);
        boundMaterial = draw.material;
      }
      const MeshRange& mesh = scene.meshes[scene.instanceData[draw.instance].mesh];
      vkCmdDrawIndexed(cmd, mesh.indexCount, 1, mesh.firstIndex, 0, draw.instance);
    }
  }
  vkCmdEndRendering(cmd);
  return drawn;
}

}  // namespace spec::render

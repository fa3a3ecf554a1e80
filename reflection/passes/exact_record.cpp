#include "reflection/passes/exact_record.h"

#include <vector>

#include "engine/gpu/barriers.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "shared/reflection_passes.h"

namespace spec::reflection::detail {

namespace {

constexpr VkShaderStageFlags kGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkImageLayout kDepthAttachment = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
constexpr VkImageLayout kColorAttachment = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
constexpr VkImageAspectFlags kDepthStencilAspects =
    VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;


VkClearValue depthClear() {
  VkClearValue clear{};
  clear.depthStencil = {1.0f, 0};
  return clear;
}

void beginRendering(VkCommandBuffer cmd, VkExtent2D extent, const VkRenderingAttachmentInfo* color,
                    const VkRenderingAttachmentInfo* depth,
                    const VkRenderingAttachmentInfo* stencil) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = color ? 1 : 0;
  rendering.pColorAttachments = color;
  rendering.pDepthAttachment = depth;
  rendering.pStencilAttachment = stencil;
  vkCmdBeginRendering(cmd, &rendering);
  gpu::setViewportAndScissor(cmd, extent);
}

gpu_shared::ReflectionPush pushFor(const ExactReflections& r, const ExactReflector& x,
                                   uint32_t slot = 0) {
  gpu_shared::ReflectionPush push{};
  push.viewProjection = r.viewProjection;
  push.eye = r.eye;
  push.reflector = x.setup.surface.instance;
  push.depthRange = r.depthRange;
  push.slot = slot;
  push.lightCount = uint32_t(r.renderer->scene->lightData.size());
  return push;
}

void drawReflector(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x) {
  const render::GpuScene& scene = *r.renderer->scene;
  const render::MeshRange& mesh = scene.meshes[scene.instanceData[x.setup.surface.instance].mesh];
  vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, mesh.indexCount, 1, mesh.firstIndex, 0, 0);
}

void bindDrawSets(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x,
                  uint32_t material) {
  const VkDescriptorSet sets[] = {x.drawSet, r.materialSets[material]};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.drawLayout, 0, 2, sets, 0,
                          nullptr);
}

}  // namespace

// Pass 1 (compute): resets the indirect commands and compacts every other
// instance's triangles.
void recordCompaction(VkCommandBuffer cmd, const ExactReflections& r) {
  std::vector<VkDrawIndexedIndirectCommand> initial(r.reflectedSlots.size());
  for (uint32_t s = 0; s < initial.size(); ++s)
    initial[s] = {0, 1, r.slotCompactedFirst[s], 0, s};
  for (const ExactReflector& x : r.reflectors) {
    if (!x.onScreen) continue;
    vkCmdUpdateBuffer(cmd, x.commands.buffer, 0,
                      initial.size() * sizeof(VkDrawIndexedIndirectCommand), initial.data());
  }
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.compactPipeline);
  for (const ExactReflector& x : r.reflectors) {
    if (!x.onScreen) continue;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.computeLayout, 0, 1,
                            &x.computeSet, 0, nullptr);
    for (uint32_t s = 0; s < r.reflectedSlots.size(); ++s) {
      if (r.reflectedSlots[s] == x.setup.surface.instance) continue;  // not in itself
      const gpu_shared::ReflectionPush push = pushFor(r, x, s);
      vkCmdPushConstants(cmd, r.computeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cmd, (r.slotTriangles[s] + SPEC_COMPACT_LOCAL_SIZE - 1) / SPEC_COMPACT_LOCAL_SIZE,
                    1, 1);
    }
  }
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT,
                     VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT);
}

// Pass 2: the frontmost back faces of a closed reflector (an open one leaves
// the cleared far depth: nothing is discarded), then ready for sampling.
void recordBackFaces(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x) {
  const VkExtent2D extent = r.renderer->targets.extent;
  gpu::imageBarrier(cmd, x.backDepth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    kDepthAttachment, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                    gpu::image_use::DepthStencilAttachment.stage,
                    gpu::image_use::DepthStencilAttachment.access);
  const VkRenderingAttachmentInfo depth =
      gpu::renderingAttachment(x.backDepth.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
  beginRendering(cmd, extent, nullptr, &depth, nullptr);
  if (x.closed) {
    const render::GpuScene& scene = *r.renderer->scene;
    const gpu_shared::InstanceData& data = scene.instanceData[x.setup.surface.instance];
    const bool mirrored = glm::determinant(glm::mat3(data.objectToWorld)) < 0.0f;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.backFacePipelines[mirrored]);
    bindDrawSets(cmd, r, x, data.material);
    const gpu_shared::ReflectionPush push = pushFor(r, x);
    vkCmdPushConstants(cmd, r.drawLayout, kGraphics, 0, sizeof(push), &push);
    drawReflector(cmd, r, x);
  }
  vkCmdEndRendering(cmd);
  gpu::imageBarrier(cmd, x.backDepth.image, VK_IMAGE_ASPECT_DEPTH_BIT, kDepthAttachment, kReadOnly,
                    gpu::image_use::DepthStencilAttachment.stage,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

// Passes 3 and 4: the stencil mask, then the reflected scene inside it.
void recordReflectedScene(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x) {
  const render::GpuScene& scene = *r.renderer->scene;
  const VkImageMemoryBarrier2 discard[] = {
      gpu::makeImageBarrier(r.reflection.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_UNDEFINED, kColorAttachment,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                            gpu::image_use::ColorAttachment.stage,
                            gpu::image_use::ColorAttachment.access),
      gpu::makeImageBarrier(r.depthStencil.image, kDepthStencilAspects, VK_IMAGE_LAYOUT_UNDEFINED,
                            kDepthAttachment, gpu::image_use::DepthStencilAttachment.stage,
                            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                            gpu::image_use::DepthStencilAttachment.stage,
                            gpu::image_use::DepthStencilAttachment.access)};
  gpu::pipelineBarrier(cmd, {}, discard);

  VkClearValue black{};
  const VkRenderingAttachmentInfo color =
      gpu::renderingAttachment(r.reflection.view, kColorAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, black);
  const VkRenderingAttachmentInfo depth =
      gpu::renderingAttachment(r.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
  beginRendering(cmd, r.renderer->targets.extent, &color, &depth, &depth);
  const gpu_shared::ReflectionPush push = pushFor(r, x);

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.maskPipeline);
  const uint32_t reflectorMaterial = scene.instanceData[x.setup.surface.instance].material;
  bindDrawSets(cmd, r, x, reflectorMaterial);
  vkCmdPushConstants(cmd, r.drawLayout, kGraphics, 0, sizeof(push), &push);
  vkCmdDraw(cmd, 3, 1, 0, 0);

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.reflectedPipeline);
  vkCmdBindIndexBuffer(cmd, x.compacted.buffer, 0, VK_INDEX_TYPE_UINT32);
  uint32_t boundMaterial = reflectorMaterial;
  for (uint32_t s = 0; s < r.reflectedSlots.size(); ++s) {
    const uint32_t instance = r.reflectedSlots[s];
    if (instance == x.setup.surface.instance) continue;
    const uint32_t material = scene.instanceData[instance].material;
    if (material != boundMaterial) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.drawLayout, 1, 1,
                              &r.materialSets[material], 0, nullptr);
      boundMaterial = material;
    }
    vkCmdDrawIndexedIndirect(cmd, x.commands.buffer, s * sizeof(VkDrawIndexedIndirectCommand), 1,
                             sizeof(VkDrawIndexedIndirectCommand));
  }
  vkCmdEndRendering(cmd);
}

// Pass 5: adds mirrorReflectance * reflected radiance on the reflector's pixels.
void recordComposite(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x,
                     const render::FrameTargets& targets) {
  const VkImageMemoryBarrier2 before[] = {
      gpu::makeImageBarrier(r.reflection.image, VK_IMAGE_ASPECT_COLOR_BIT, kColorAttachment,
                            kReadOnly, gpu::image_use::ColorAttachment.stage,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                            VK_ACCESS_2_SHADER_SAMPLED_READ_BIT),
      gpu::makeImageBarrier(r.depthStencil.image, kDepthStencilAspects, kDepthAttachment,
                            kDepthAttachment, gpu::image_use::DepthStencilAttachment.stage,
                            gpu::image_use::DepthStencilAttachment.access,
                            gpu::image_use::DepthStencilAttachment.stage,
                            gpu::image_use::DepthStencilAttachment.access),
      // The forward pass's (or the previous reflector's) colour writes first.
      gpu::makeImageBarrier(targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT, kColorAttachment,
                            kColorAttachment, gpu::image_use::ColorAttachment.stage,
                            gpu::image_use::ColorAttachment.access,
                            gpu::image_use::ColorAttachment.stage,
                            gpu::image_use::ColorAttachment.access)};
  gpu::pipelineBarrier(cmd, {}, before);

  const VkRenderingAttachmentInfo color =
      gpu::renderingAttachment(targets.color.view, kColorAttachment, VK_ATTACHMENT_LOAD_OP_LOAD);
  // Depth cleared for the reflector's own frontmost-surface test; stencil kept.
  const VkRenderingAttachmentInfo depth =
      gpu::renderingAttachment(r.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
  const VkRenderingAttachmentInfo stencil =
      gpu::renderingAttachment(r.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_LOAD);
  beginRendering(cmd, targets.extent, &color, &depth, &stencil);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.compositePipeline);
  const render::GpuScene& scene = *r.renderer->scene;
  bindDrawSets(cmd, r, x, scene.instanceData[x.setup.surface.instance].material);
  const gpu_shared::ReflectionPush push = pushFor(r, x);
  vkCmdPushConstants(cmd, r.drawLayout, kGraphics, 0, sizeof(push), &push);
  drawReflector(cmd, r, x);
  vkCmdEndRendering(cmd);
}

}  // namespace spec::reflection::detail

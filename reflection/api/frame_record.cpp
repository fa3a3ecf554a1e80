// specularRecordFrame and specularCmdCopySolverResults: the GPU half, recorded
// into the host's command buffer from a FramePlan (see frame_plan.h).
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "engine/gpu/barriers.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/distant_envmap.h"
#include "reflection/api/edge_pass.h"
#include "reflection/api/frame_plan.h"
#include "reflection/api/patch_pass.h"
#include "reflection/api/second_images.h"
#include "reflection/api/temporal_reuse.h"

namespace spec::reflection::api {
namespace {

constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
constexpr VkImageLayout kDepthAttachment = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
constexpr VkImageLayout kColorAttachment = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
constexpr VkImageAspectFlags kDepthStencilAspects =
    VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
constexpr VkShaderStageFlags kGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 kStorageRead = VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
constexpr VkAccessFlags2 kStorageWrite = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr uint32_t kLocalSize = SPEC_HOST_LOCAL_SIZE;

uint32_t groups(uint32_t count) { return (count + kLocalSize - 1) / kLocalSize; }

VkClearValue depthClear() {
  VkClearValue clear{};
  clear.depthStencil = {1.0f, 0};
  return clear;
}

class Recorder {
 public:
  Recorder(SpecularContext_T& c, const FramePlan& plan, const std::vector<EdgeSets>& edges,
           const std::vector<VkDescriptorSet>& patchSets, VkCommandBuffer cmd)
      : c_(c), p_(c.pipelines), plan_(plan), f_(*plan.frame), slot_(c.slots[plan.slotIndex]),
        edges_(edges), patchSets_(patchSets), cmd_(cmd) {}

  void record() {
    if (!c_.standInsCleared) clearStandIns();
    timestamp(0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    const bool any = std::any_of(plan_.reflectors.begin(), plan_.reflectors.end(),
                                 [](const PlannedReflector& x) { return x.onScreen; });
    if (any) {
      solve();
      timestamp(1, kCompute);
      recorded("solve");
      compact();
      timestamp(2, kCompute);
      recorded("compact");
      if (plan_.ownShadows) {
        recordOwnShadows(cmd_, c_, plan_, slot_);
        recorded("own shadows");
      }
      const SpecularReflector* lastBackFaces = nullptr;
      for (const PlannedReflector& x : plan_.reflectors) {
        // A second image is drawn in its first's passes (second_images.h).
        if (!x.onScreen || x.secondImage()) continue;
        // With an id mask, later patches are drawn in their patch 0's passes (patch_pass.h).
        if (x.patch > 1 && patchesShareTheirPasses()) continue;
        if (recordDistantCapture(cmd_, c_, plan_, uint32_t(&x - plan_.reflectors.data())))
          recorded("distant capture");
        // A reflector's later patches (patch_pass.h) reuse its back faces.
        if (x.patch <= 1 || x.host != lastBackFaces) backFaces(x);
        lastBackFaces = x.host;
        recorded("back faces");
        reflectedScene(x);
        recorded("reflected scene");
        composite(x);
        recorded("composite");
      }
    } else {
      timestamp(1, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
      timestamp(2, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    }
    timestamp(3, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
  }

 private:
  bool patchesShareTheirPasses() const { return c_.desc.maskSource == SPECULAR_MASK_SOURCE_ID_IMAGE; }

  void recorded(const char* pass) {
    if (f_.passRecorded) f_.passRecorded(f_.passRecordedUserData, pass, cmd_);
  }

  void timestamp(uint32_t index, VkPipelineStageFlags2 stage) {
    if (f_.timestampPool) vkCmdWriteTimestamp2(cmd_, stage, f_.timestampPool, f_.firstTimestamp + index);
  }

  // The 1x1 stand-ins (white base colour, far shadow depth), once per context.
  void clearStandIns() {
    gpu::transitionImage(cmd_, c_.white.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::Undefined,
                         gpu::image_use::TransferDestination);
    gpu::transitionImage(cmd_, c_.noShadows.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                         gpu::image_use::Undefined, gpu::image_use::TransferDestination);
    const VkClearColorValue white{{1.0f, 1.0f, 1.0f, 1.0f}};
    const VkImageSubresourceRange color{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd_, c_.white.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &white, 1, &color);
    const VkClearDepthStencilValue far{1.0f, 0};
    const VkImageSubresourceRange depth{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    vkCmdClearDepthStencilImage(cmd_, c_.noShadows.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &far,
                                1, &depth);
    gpu::transitionImage(cmd_, c_.white.image, VK_IMAGE_ASPECT_COLOR_BIT,
                         gpu::image_use::TransferDestination, gpu::image_use::FragmentSampled);
    gpu::transitionImage(cmd_, c_.noShadows.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                         gpu::image_use::TransferDestination, gpu::image_use::FragmentSampled);
    c_.standInsCleared = true;
  }

  void bindCompute(VkPipeline pipeline) {
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  }
  void bindComputeSets(VkDescriptorSet mesh, VkDescriptorSet reflector) {
    if (mesh)
      vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, p_.computeLayout, 0, 1, &mesh, 0,
                              nullptr);
    vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_COMPUTE, p_.computeLayout, 1, 1, &reflector,
                            0, nullptr);
  }
  void pushCompute(const gpu_shared::HostComputePush& push) {
    vkCmdPushConstants(cmd_, p_.computeLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  }

  // Every instance's vertices into each reflector's space, the solve there,
  // and its answers back to world space.
  // A reflector that reuses the slot's last solution (temporal_reuse.h) records
  // none of it: its positions and answers are already in its buffers.

  void solve() {
    fillSkipped();
    if (std::none_of(plan_.reflectors.begin(), plan_.reflectors.end(),
                    [](const PlannedReflector& x) { return x.solvesNow(); })) {
      // The answers of the slot's last frame, for this frame's reads.
      gpu::memoryBarrier(cmd_, kCompute, kStorageWrite,
                         kCompute | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                         kStorageRead | VK_ACCESS_2_TRANSFER_READ_BIT);
      return;
    }
    // Warm start reads what the slot's last frame wrote to the same buffers.
    gpu::memoryBarrier(cmd_, kCompute, kStorageWrite, kCompute, kStorageRead | kStorageWrite);
    bindCompute(p_.transform);
    for (const PlannedReflector& x : plan_.reflectors) {
      if (!x.solvesNow()) continue;
      for (uint32_t i = 0; i < f_.instanceCount; ++i) {
        if (!x.solves[i]) continue;
        bindComputeSets(plan_.instanceMeshSets[i], x.computeSet);
        gpu_shared::HostComputePush push{};
        push.objectToLocal = x.worldToLocal * plan_.objectToWorld[i];
        push.instance = i;
        push.vertexCount = f_.instances[i].mesh->desc.vertexCount;
        push.trackMotion = x.trackMotion ? 1u : 0u;
        pushCompute(push);
        vkCmdDispatch(cmd_, groups(push.vertexCount), 1, 1);
      }
    }
    gpu::memoryBarrier(cmd_, kCompute, kStorageWrite, kCompute, kStorageRead);
    const SolveWhere solveWhere = [this](const std::function<bool(const PlannedReflector&)>& which,
                                         uint32_t flags, uint32_t maxIterations) {
      for (const PlannedReflector& x : plan_.reflectors) {
        if (!x.solvesNow() || !which(x)) continue;
        for (const auto& [first, end] : solvedRuns(x)) {
          gpu_shared::SolverParams params = x.params;
          params.counts = glm::uvec2(end, first);
          params.flags |= flags;
          if (maxIterations > 0) params.kinds.w = std::min(params.kinds.w, maxIterations);
          if (c_.desc.disabledSkipRules & SPECULAR_SKIP_NO_REFLECTION_EARLY) params.flags &= ~SPEC_SOLVER_SHADOW_EXIT;
          recordSolve(cmd_, c_.solverPass, x.solverSet, params);
        }
      }
    };
    // A split reflector's later patches start from what its patch 0 found
    // (patch_pass.h): solved after it.
    // A concave mirror's second images start from its first's (second_images.h).
    solveWhere([](const PlannedReflector& x) { return x.patch <= 1 && !x.secondImage(); }, 0, 0);
    gpu::memoryBarrier(cmd_, kCompute, kStorageWrite, kCompute, kStorageRead | kStorageWrite);
    const SolvedRuns runs = [this](const PlannedReflector& x) { return solvedRuns(x); };
    recordPatchSolves(cmd_, c_, plan_, patchSets_, runs, solveWhere);
    recordSecondImageSolves(cmd_, c_, plan_, runs, solveWhere);
    bindCompute(p_.resultsToWorld);
    for (const PlannedReflector& x : plan_.reflectors) {
      if (!x.solvesNow() || !x.cubeMap) continue;  // analytic ones were solved in world space
      bindComputeSets(VK_NULL_HANDLE, x.computeSet);
      gpu_shared::HostComputePush push{};
      push.objectToLocal = x.localToWorld;
      push.lengthScale = x.scale;
      push.resultCount = plan_.worldVertices;
      pushCompute(push);
      vkCmdDispatch(cmd_, groups(plan_.worldVertices), 1, 1);
    }
    gpu::memoryBarrier(cmd_, kCompute, kStorageWrite,
                       kCompute | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                       kStorageRead | VK_ACCESS_2_TRANSFER_READ_BIT);
  }

  // The world-vertex ranges [first, end) of consecutive solved instances.
  std::vector<std::pair<uint32_t, uint32_t>> solvedRuns(const PlannedReflector& x) const {
    std::vector<std::pair<uint32_t, uint32_t>> runs;
    for (uint32_t i = 0; i < f_.instanceCount; ++i) {
      const uint32_t first = plan_.firstVertex[i], end = plan_.vertexEnd(i);
      if (!x.solves[i] || end == first) continue;
      if (!runs.empty() && runs.back().second == first) runs.back().second = end;
      else runs.emplace_back(first, end);
    }
    return runs;
  }

  // The results of vertices a reflector skips read as no reflection: every
  // 32-bit word of their SolverResult is SPEC_SOLVER_NO_REFLECTION (so status
  // and iterations are 2, P a denormal near 0) for a host that copies them out.
  void fillSkipped() {
    bool filled = false;
    for (uint32_t r = 0; r < plan_.reflectors.size(); ++r) {
      const PlannedReflector& x = plan_.reflectors[r];
      if (!x.solvesNow()) continue;  // a reused solution has its fills already
      for (uint32_t i = 0; i < f_.instanceCount; ++i) {
        const uint32_t first = plan_.firstVertex[i], end = plan_.vertexEnd(i);
        if (x.solves[i] || end == first) continue;
        constexpr VkDeviceSize kResult = sizeof(gpu_shared::SolverResult);
        vkCmdFillBuffer(cmd_, slot_.reflectors[r].results.buffer, first * kResult, (end - first) * kResult,
                        SPEC_SOLVER_NO_REFLECTION);
        filled = true;
      }
    }
    if (filled)
      gpu::memoryBarrier(cmd_, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         kCompute | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                         kStorageRead | kStorageWrite | VK_ACCESS_2_TRANSFER_READ_BIT);
  }

  // Per reflector, every other instance's triangles whose vertices converged
  // (the paper's edges), or the edge pass: those, plus the clipped and
  // subdivided ones as extra triangles.
  void compact() {
    for (uint32_t r = 0; r < plan_.reflectors.size(); ++r) {
      if (!plan_.reflectors[r].onScreen || f_.instanceCount == 0) continue;
      const VkBufferCopy copy{0, 0, f_.instanceCount * sizeof(VkDrawIndexedIndirectCommand)};
      vkCmdCopyBuffer(cmd_, slot_.initialCommands.buffer, slot_.reflectors[r].commands.buffer, 1, &copy);
      if (!edges_.empty()) recordEdgeDrawReset(cmd_, c_, plan_, r);
    }
    // Copies and the edge statistics' fill.
    gpu::memoryBarrier(cmd_, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       kCompute, kStorageRead | kStorageWrite);
    if (!edges_.empty()) {
      for (uint32_t r = 0; r < plan_.reflectors.size(); ++r)
        if (plan_.reflectors[r].onScreen) recordEdgePass(cmd_, c_, plan_, r, edges_[r]);
    } else {
      compactVertices();
    }
    // The edge statistics for specularCmdCopyEdgeStats too.
    gpu::memoryBarrier(cmd_, kCompute, kStorageWrite,
                       VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT |
                           VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                           kStorageRead | VK_ACCESS_2_TRANSFER_READ_BIT);
  }

  void compactVertices() {
    bindCompute(p_.compact);
    for (const PlannedReflector& x : plan_.reflectors) {
      if (!x.onScreen) continue;
      for (uint32_t i = 0; i < f_.instanceCount; ++i) {
        if (i == x.host->instance || !x.solves[i]) continue;  // not in itself, nor what it cannot show
        bindComputeSets(plan_.instanceMeshSets[i], x.computeSet);
        gpu_shared::HostComputePush push{};
        push.objectToLocal = plan_.worldToPixels();
        push.instance = i;
        push.command = i;
        push.cullTriangles = x.cullTriangles ? 1u : 0u;
        push.screenRect = rectCorners(x.screenRect);
        pushCompute(push);
        vkCmdDispatch(cmd_, groups(plan_.drawn[i].triangleCount), 1, 1);
      }
    }
  }

  gpu_shared::HostDrawPush drawPush(const PlannedReflector& x) const {
    gpu_shared::HostDrawPush push{};
    push.viewProjection = plan_.viewProjection;
    push.eye = plan_.eye;
    push.instance = x.drawEntry;
    push.depthScale = x.depthScale;
    push.lightCount = plan_.lightCount;
    push.maskId = x.host->maskId;
    push.projection22 = plan_.projection22;
    push.projection32 = plan_.projection32;
    push.maskTolerance = f_.maskDepthTolerance > 0.0f ? f_.maskDepthTolerance : 1e-4f;
    return push;
  }

  void bindDrawSets(const PlannedReflector& x, VkDescriptorSet mesh, VkDescriptorSet texture) {
    const VkDescriptorSet sets[] = {mesh, x.drawSet, texture};
    vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p_.drawLayout, 0, 3, sets, 0,
                            nullptr);
    const gpu_shared::HostDrawPush push = drawPush(x);
    vkCmdPushConstants(cmd_, p_.drawLayout, kGraphics, 0, sizeof(push), &push);
  }

  uint32_t reflectorIndexCount(const PlannedReflector& x) const {
    return x.host->mesh->desc.indexCount;
  }

  // The frontmost back faces of a closed reflector (an open one keeps the
  // cleared far depth: nothing is discarded), then ready for sampling.
  void backFaces(const PlannedReflector& x) {
    gpu::imageBarrier(cmd_, slot_.backDepth.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                      VK_IMAGE_LAYOUT_UNDEFINED, kDepthAttachment,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                      gpu::image_use::DepthStencilAttachment.stage,
                      gpu::image_use::DepthStencilAttachment.access);
    const VkRenderingAttachmentInfo depth = gpu::renderingAttachment(
        slot_.backDepth.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
    // The reflector's screen rectangle: its pixels lie there, and what the
    // passes leave outside it is never read.
    gpu::beginRendering(cmd_, f_.extent, x.screenRect, {}, &depth);
    if (x.host->mesh->desc.closed) {
      vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p_.backFaces[0]);
      bindDrawSets(x, x.meshSet, x.textureSet);
      vkCmdDraw(cmd_, reflectorIndexCount(x), 1, 0, 0);
    }
    vkCmdEndRendering(cmd_);
    gpu::imageBarrier(cmd_, slot_.backDepth.image, VK_IMAGE_ASPECT_DEPTH_BIT, kDepthAttachment,
                      kReadOnly, gpu::image_use::DepthStencilAttachment.stage,
                      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  }

  // The stencil mask from the host's depth or ids, then the reflected scene in it.
  void reflectedScene(const PlannedReflector& x) {
    const VkImageMemoryBarrier2 discard[] = {
        gpu::makeImageBarrier(slot_.reflection.image, VK_IMAGE_ASPECT_COLOR_BIT,
                              VK_IMAGE_LAYOUT_UNDEFINED, kColorAttachment,
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                              gpu::image_use::ColorAttachment.stage,
                              gpu::image_use::ColorAttachment.access),
        gpu::makeImageBarrier(slot_.depthStencil.image, kDepthStencilAspects,
                              VK_IMAGE_LAYOUT_UNDEFINED, kDepthAttachment,
                              gpu::image_use::DepthStencilAttachment.stage,
                              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                              gpu::image_use::DepthStencilAttachment.stage,
                              gpu::image_use::DepthStencilAttachment.access)};
    gpu::pipelineBarrier(cmd_, {}, discard);
    VkClearValue black{};
    const VkRenderingAttachmentInfo color = gpu::renderingAttachment(
        slot_.reflection.view, kColorAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, black);
    const VkRenderingAttachmentInfo depth = gpu::renderingAttachment(
        slot_.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
    gpu::beginRendering(cmd_, f_.extent, x.screenRect, {&color, 1}, &depth, &depth);

    bindDrawSets(x, x.meshSet, x.textureSet);
    const uint32_t r = uint32_t(&x - plan_.reflectors.data());
    if (x.patch && patchesShareTheirPasses()) {
      // Each patch where the stencil holds its value, within its rectangle.
      // Nothing else is drawn here: a mesh has no distant environment map
      // (that is a sphere's), and a split reflector no second image (those
      // are an inside mirror's, which is not split).
      recordPatchMaskFromIds(cmd_, c_, plan_, r);
      for (uint32_t patch : patchEntries(plan_, r)) {
        vkCmdSetScissor(cmd_, 0, 1, &plan_.reflectors[patch].screenRect);
        reflectedTriangles(patch, plan_.reflectors[patch].patch);
      }
      vkCmdEndRendering(cmd_);
      return;
    }
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p_.mask);
    const bool fromIds = c_.desc.maskSource == SPECULAR_MASK_SOURCE_ID_IMAGE;
    // A patch (patch_pass.h): its own triangles only.
    if (x.patch) vkCmdDraw(cmd_, x.maskIndexCount, 1, x.maskFirstIndex, 0);
    else vkCmdDraw(cmd_, fromIds ? 3 : reflectorIndexCount(x), 1, 0, 0);

    reflectedTriangles(r, 1);
    // Its second images into the same depth: the nearest along each ray wins.
    for (uint32_t second : secondImagesOf(plan_, r)) reflectedTriangles(second, 1);
    recordDistantEnvironment(cmd_, c_, plan_, r);  // under the exact reflections
    vkCmdEndRendering(cmd_);
  }

  // Entry r's reflected triangles, where the stencil holds `stencilReference`:
  // the compacted ones, then the edge pass's.
  void reflectedTriangles(uint32_t r, uint32_t stencilReference) {
    const PlannedReflector& x = plan_.reflectors[r];
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p_.reflected);
    vkCmdSetStencilReference(cmd_, VK_STENCIL_FACE_FRONT_AND_BACK, stencilReference);
    vkCmdBindIndexBuffer(cmd_, slot_.reflectors[r].compacted.buffer, 0, VK_INDEX_TYPE_UINT32);
    for (uint32_t i = 0; i < f_.instanceCount; ++i) {
      if (i == x.host->instance || !x.solves[i]) continue;
      bindDrawSets(x, plan_.instanceMeshSets[i], plan_.instanceTextureSets[i]);
      vkCmdDrawIndexedIndirect(cmd_, slot_.reflectors[r].commands.buffer,
                               i * sizeof(VkDrawIndexedIndirectCommand), 1,
                               sizeof(VkDrawIndexedIndirectCommand));
    }
    if (!edges_.empty()) recordEdgeDraws(cmd_, c_, plan_, r, edges_[r], drawPush(x), stencilReference);
  }

  // mirrorReflectance * reflected radiance added onto the host's colour target.
  void composite(const PlannedReflector& x) {
    const VkImageMemoryBarrier2 before[] = {
        gpu::makeImageBarrier(slot_.reflection.image, VK_IMAGE_ASPECT_COLOR_BIT, kColorAttachment,
                              kReadOnly, gpu::image_use::ColorAttachment.stage,
                              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT),
        gpu::makeImageBarrier(slot_.depthStencil.image, kDepthStencilAspects, kDepthAttachment,
                              kDepthAttachment, gpu::image_use::DepthStencilAttachment.stage,
                              gpu::image_use::DepthStencilAttachment.access,
                              gpu::image_use::DepthStencilAttachment.stage,
                              gpu::image_use::DepthStencilAttachment.access),
        // The host's (or the previous reflector's) colour writes first.
        gpu::makeImageBarrier(f_.colorImage, VK_IMAGE_ASPECT_COLOR_BIT, kColorAttachment,
                              kColorAttachment, gpu::image_use::ColorAttachment.stage,
                              gpu::image_use::ColorAttachment.access,
                              gpu::image_use::ColorAttachment.stage,
                              gpu::image_use::ColorAttachment.access)};
    gpu::pipelineBarrier(cmd_, {}, before);
    const VkRenderingAttachmentInfo color =
        gpu::renderingAttachment(f_.colorView, kColorAttachment, VK_ATTACHMENT_LOAD_OP_LOAD);
    // Depth cleared for the reflector's own frontmost surface; stencil kept.
    const VkRenderingAttachmentInfo depth = gpu::renderingAttachment(
        slot_.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_CLEAR, depthClear());
    const VkRenderingAttachmentInfo stencil =
        gpu::renderingAttachment(slot_.depthStencil.view, kDepthAttachment, VK_ATTACHMENT_LOAD_OP_LOAD);
    gpu::beginRendering(cmd_, f_.extent, x.screenRect, {&color, 1}, &depth, &stencil);
    // The frontmost depth first, then the reflection added only there, once a
    // pixel (see createPipelines): a farther face drawn before a nearer one
    // must not add the reflection a second time.
    // A patch: its own triangles (its mask is where they are frontmost), or
    // all of them where the patches share their passes.
    bindDrawSets(x, x.meshSet, x.textureSet);
    for (VkPipeline pipeline : {p_.compositeDepth, p_.composite}) {
      vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      if (x.patch && !patchesShareTheirPasses()) vkCmdDraw(cmd_, x.maskIndexCount, 1, x.maskFirstIndex, 0);
      else vkCmdDraw(cmd_, reflectorIndexCount(x), 1, 0, 0);
    }
    vkCmdEndRendering(cmd_);
  }

  SpecularContext_T& c_;
  const Pipelines& p_;
  const FramePlan& plan_;
  const SpecularFrameDesc& f_;
  FrameSlot& slot_;
  const std::vector<EdgeSets>& edges_;  // per reflector; empty: the paper's edges
  const std::vector<VkDescriptorSet>& patchSets_;  // per reflector (patch_pass.h)
  VkCommandBuffer cmd_;
};

// The sizes of earlier versions' structs: fields after them are optional.
constexpr uint32_t kFrameStatsSize01 = offsetof(SpecularFrameStats, memoryAllocateCalls);
constexpr uint32_t kFrameStatsSize02 = offsetof(SpecularFrameStats, solvedReflectors);
constexpr uint32_t kFrameDescSize02 = offsetof(SpecularFrameDesc, passRecorded);

void writeMemoryStats(const SpecularContext_T& c, SpecularFrameStats& stats) {
  const gpu::MemoryPoolStats memory = c.memoryPool->stats();
  stats.memoryAllocateCalls = memory.allocateCalls;
  stats.memoryBlocks = memory.liveBlocks;
  stats.memoryBlockBytes = memory.blockBytes;
  stats.memoryUsedBytes = memory.usedBytes;
}

// The slot of a copy's arguments, checked: a recorded frame with that reflector.
const FrameSlot& recordedSlot(const SpecularContext_T& c, VkCommandBuffer commandBuffer, VkBuffer dst,
                              uint32_t frameSlot, uint32_t reflectorIndex) {
  if (!commandBuffer || !dst) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "commandBuffer and dst must be set");
  if (frameSlot >= c.slots.size())
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "frameSlot " + std::to_string(frameSlot) + " is out of range");
  const FrameSlot& slot = c.slots[frameSlot];
  if (!slot.recorded) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "no frame was recorded in this slot");
  if (reflectorIndex >= slot.onScreen.size())
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "reflectorIndex " + std::to_string(reflectorIndex) +
                                                 " is out of range (" +
                                                 std::to_string(slot.onScreen.size()) +
                                                 " reflectors in the slot's frame)");
  return slot;
}

// The slot's previous frame has finished: what waited for it goes now.
void beginSlot(SpecularContext_T& c, uint32_t slotIndex) {
  const uint32_t bit = 1u << slotIndex;
  std::vector<Deferred> kept;
  std::vector<Deferred> due;
  for (Deferred& d : c.deferred) {
    d.pendingSlots &= ~bit;
    (d.pendingSlots == 0 ? due : kept).push_back(std::move(d));
  }
  c.deferred = std::move(kept);
  for (Deferred& d : due) d.release();
  for (auto& release : c.slotReleases[slotIndex]) release();
  c.slotReleases[slotIndex] = std::move(c.pendingReleases);
  c.pendingReleases.clear();
}

}  // namespace
}  // namespace spec::reflection::api

using namespace spec::reflection::api;

extern "C" {

SpecularResult specularRecordFrame(SpecularContext context, VkCommandBuffer commandBuffer,
                                   const SpecularFrameDesc* frame, SpecularFrameStats* stats) {
  if (!context) return SPECULAR_ERROR_INVALID_ARGUMENT;
  return guarded(context->desc.log, context->desc.logUserData, "specularRecordFrame", [&] {
    if (!commandBuffer) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "commandBuffer is null");
    checkStruct(frame, SPECULAR_STRUCT_TYPE_FRAME_DESC, kFrameDescSize02, "frame");
    if (stats)
      checkStruct(stats, SPECULAR_STRUCT_TYPE_FRAME_STATS, kFrameStatsSize01, "stats");
    SpecularFrameDesc desc{};  // fields beyond the host's structSize stay zero
    std::memcpy(&desc, frame, std::min<size_t>(frame->structSize, sizeof(desc)));
    FramePlan plan = planFrame(*context, desc);
    addPatchReflectors(*context, plan);
    beginSlot(*context, plan.slotIndex);
    bindFrame(*context, plan);
    bindDistant(*context, plan);
    planTemporalReuse(*context, plan);
    const std::vector<VkDescriptorSet> patchSets = bindPatches(*context, plan);
    const std::vector<EdgeSets> edges = bindEdges(*context, plan);
    Recorder(*context, plan, edges, patchSets, commandBuffer).record();
    rememberSolves(*context, plan);
    FrameSlot& slot = context->slots[plan.slotIndex];
    slot.worldVertexCount = plan.worldVertices;
    // The host's reflectors (a split one's patches after them are internal).
    slot.onScreen.assign(desc.reflectorCount, false);
    uint32_t onScreen = 0, reused = 0, warm = 0;
    uint64_t solved = 0;
    for (size_t r = 0; r < desc.reflectorCount; ++r) {
      const PlannedReflector& x = plan.reflectors[r];
      slot.onScreen[r] = x.onScreen;
      onScreen += x.onScreen ? 1 : 0;
      reused += x.onScreen && x.reuseSolution ? 1 : 0;
      warm += x.onScreen && (x.params.flags & SPEC_SOLVER_WARM_USE) != 0 ? 1 : 0;
    }
    // Every solve counts, the internal reflectors' (patches, second images) too.
    for (const PlannedReflector& x : plan.reflectors)
      for (uint32_t i = 0; x.solvesNow() && i < plan.firstVertex.size(); ++i)
        if (x.solves[i]) solved += plan.vertexEnd(i) - plan.firstVertex[i];
    slot.recorded = true;
    if (stats) {
      stats->reflectorsOnScreen = onScreen;
      stats->solvedVertices = uint32_t(std::min<uint64_t>(solved, UINT32_MAX));
      if (stats->structSize >= kFrameStatsSize02) writeMemoryStats(*context, *stats);
      if (stats->structSize >= sizeof(SpecularFrameStats)) {
        stats->solvedReflectors = onScreen - reused;
        stats->reusedReflectors = reused;
        stats->warmStartedReflectors = warm;
      }
    }
  });
}

SpecularResult specularCmdCopyEdgeStats(SpecularContext context, VkCommandBuffer commandBuffer,
                                        uint32_t frameSlot, uint32_t reflectorIndex, VkBuffer dst,
                                        VkDeviceSize dstOffset, VkDeviceSize* bytesWritten) {
  if (bytesWritten) *bytesWritten = 0;
  if (!context) return SPECULAR_ERROR_INVALID_ARGUMENT;
  return guarded(context->desc.log, context->desc.logUserData, "specularCmdCopyEdgeStats", [&] {
    const FrameSlot& slot = recordedSlot(*context, commandBuffer, dst, frameSlot, reflectorIndex);
    if (!slot.onScreen[reflectorIndex] || context->edges.mode == SPECULAR_EDGES_VERTICES) return;
    const VkBufferCopy copy{0, dstOffset, sizeof(SpecularEdgeStats)};
    vkCmdCopyBuffer(commandBuffer, slot.reflectors[reflectorIndex].edgeStats.buffer, dst, 1, &copy);
    if (bytesWritten) *bytesWritten = sizeof(SpecularEdgeStats);
  });
}

SpecularResult specularCmdCopySolverResults(SpecularContext context, VkCommandBuffer commandBuffer,
                                            uint32_t frameSlot, uint32_t reflectorIndex,
                                            VkBuffer dst, VkDeviceSize dstOffset,
                                            VkDeviceSize* bytesWritten) {
  if (bytesWritten) *bytesWritten = 0;
  if (!context) return SPECULAR_ERROR_INVALID_ARGUMENT;
  return guarded(context->desc.log, context->desc.logUserData, "specularCmdCopySolverResults", [&] {
    const FrameSlot& slot = recordedSlot(*context, commandBuffer, dst, frameSlot, reflectorIndex);
    if (!slot.onScreen[reflectorIndex] || slot.worldVertexCount == 0) return;
    const VkDeviceSize bytes = VkDeviceSize(slot.worldVertexCount) * sizeof(spec::gpu_shared::SolverResult);
    const VkBufferCopy copy{0, dstOffset, bytes};
    vkCmdCopyBuffer(commandBuffer, slot.reflectors[reflectorIndex].results.buffer, dst, 1, &copy);
    if (bytesWritten) *bytesWritten = bytes;
  });
}

}  // extern "C"

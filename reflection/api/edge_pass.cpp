#include "reflection/api/edge_pass.h"

#include <cstring>
#include <set>
#include <string>
#include <tuple>
#include <utility>

#include "engine/gpu/barriers.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "host_edges_analytic_comp.spv.h"
#include "host_edges_classify_comp.spv.h"
#include "host_edges_cube_comp.spv.h"
#include "host_edges_patch_comp.spv.h"
#include "host_reflected_edges_vert.spv.h"
#include "host_reflected_frag.spv.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/frame_plan.h"
#include "reflection/api/reflector_patches.h"
#include "shared/host_edges.h"

namespace spec::reflection::api {
namespace {

constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkShaderStageFlags kGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkDescriptorType kStorageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr uint32_t kLocalSize = SPEC_HOST_LOCAL_SIZE;
// Steps of the bisection for the end of a reflection on an edge: 2^-6 of
// the edge, under a pixel where its reflection is under 64 pixels long.
constexpr uint32_t kBisections = 6;
// A later patch's (2^-4 of the edge): its cut where the solves ran out of
// iterations is carried on anyway (kPatchCutReach), and the patch's mask
// trims the rest. On the built-in scene at 512x512 (lavapipe, 2026-12-25),
// every reflection, mean FLIP over the teapot's body (tests/passes/
// flip_mean.py): 0.0441 to 0.0443 at 6, 0.0443 at 4, 0.0456 at 3; at 4 the
// every-reflection frame took 2.33 to 2.47 times one reflection's against
// 2.58 to 2.69 at 6 (three alternating runs of `specular_passes_timing 512
// 5`), and ApiCreaseTest counted 406 holes against 429 (387 against 407 at
// the built-in view).
constexpr uint32_t kPatchBisections = 4;
// A reflected edge shorter than this many refinePixels is not tested: an arc
// whose chord is c px misses it by about c * angle / 8, so at 16 times the
// allowed miss the arc would have to turn by half a radian. On the built-in
// scene at 512x512 (lavapipe, 2026-12-15) 4, 8 and 16 times list 17429, 7942
// and 3334 triangles and refine 625, 617 and 488 of them, at mean FLIP
// 0.0850, 0.0850 and 0.0854 over the teapot: the pass's cost follows the list.
constexpr float kMinChordInRefinePixels = 16.0f;
// How far a later patch's cut where its solves ran out of iterations is
// carried past its last probe that reflects, in last bisection intervals
// (host_edges.glsl's boundary). On the built-in scene at 512x512 (lavapipe,
// 2026-12-15), every reflection, mean FLIP over the teapot's body (means of
// 3 renders; one render varies by up to 0.001, the order of the extra
// triangles being the atomics'): 0.0554 not carried, 0.0532 at 4, 0.0521 at
// 6, 0.0512 at 8, 0.0518 at 12, one render 0.0530 at 16 (the top of the
// body, where the lid, its ring and neck meet it, fills in: 0.141 -> 0.097
// mean over its rows at 8, while farther the rows below it and the base get
// worse). Those were at 6 bisections; at kPatchBisections' 4 (intervals 4
// times as long) 8 still gave the best (mean FLIP 0.0443 against 0.0461 at 2,
// the same 1/8 of the edge as 8 at 6 bisections).
constexpr float kPatchCutReach = 8.0f;

// A compute pipeline of the pass made from `code` on first use, into `pipeline`.
template <size_t N>
VkPipeline computePipeline(SpecularContext_T& c, VkPipeline& pipeline, const uint32_t (&code)[N],
                           const VkSpecializationInfo* specialization) {
  if (pipeline) return pipeline;
  const VkAllocationCallbacks* cb = c.edgePipelines.callbacks;
  VkShaderModule shader = gpu::createShaderModule(c.gpu.device, code, cb);
  gpu::ScopeExit release([&] { vkDestroyShaderModule(c.gpu.device, shader, cb); });
  pipeline = gpu::createComputePipeline(c.gpu.device, c.edgePipelines.computeLayout, shader,
                                        specialization, "main", c.desc.pipelineCache, cb);
  return pipeline;
}

// The second step's pipeline for one reflector kind and mirror side, or for
// a split mesh reflector's later patch (`patch`).
VkPipeline workPipeline(SpecularContext_T& c, uint32_t kind, uint32_t side, bool patch) {
  const uint32_t kinds[2] = {kind, side};
  const VkSpecializationMapEntry entries[2] = {{0, 0, sizeof(uint32_t)},
                                               {1, sizeof(uint32_t), sizeof(uint32_t)}};
  const VkSpecializationInfo specialization{2, entries, sizeof(kinds), kinds};
  EdgePipelines& e = c.edgePipelines;
  if (patch) return computePipeline(c, e.patchCompute[side], spv_host_edges_patch_comp, &specialization);
  return kind == SPEC_REFLECTOR_CUBE_MAP
             ? computePipeline(c, e.compute[kind][side], spv_host_edges_cube_comp, &specialization)
             : computePipeline(c, e.compute[kind][side], spv_host_edges_analytic_comp, &specialization);
}

// Whether `x` is a split reflector's later patch, cut by host_edges_patch.comp.
// Patch 0 (the body) is cut as a whole reflector: where its probes run onto
// a neighbour's reflection across a smooth border (its normals continuous)
// they are nearly right and fill the pixels up to the neighbour's cut (on
// the built-in scene the top of the teapot got worse with the test there).
bool laterPatch(const PlannedReflector& x) { return x.patch > 1; }

// The made pipeline workPipeline gives for `x` (null before it is made).
VkPipeline madeWorkPipeline(const EdgePipelines& e, const PlannedReflector& x) {
  return laterPatch(x) ? e.patchCompute[x.params.kinds.z] : e.compute[x.params.kinds.y][x.params.kinds.z];
}

// The extra triangles' pipeline: the reflected scene's state, its own vertex stage.
VkPipeline drawPipeline(SpecularContext_T& c) {
  EdgePipelines& e = c.edgePipelines;
  if (e.draw) return e.draw;
  const VkAllocationCallbacks* cb = e.callbacks;
  VkShaderModule vertex = gpu::createShaderModule(c.gpu.device, spv_host_reflected_edges_vert, cb);
  gpu::ScopeExit releaseVertex([&] { vkDestroyShaderModule(c.gpu.device, vertex, cb); });
  VkShaderModule fragment = gpu::createShaderModule(c.gpu.device, spv_host_reflected_frag, cb);
  gpu::ScopeExit releaseFragment([&] { vkDestroyShaderModule(c.gpu.device, fragment, cb); });
  gpu::GraphicsPipelineDesc desc = reflectedSceneState(c.desc.pipelineCache, c.depthStencilFormat);
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.dynamicStencilReference = true;  // as the reflected scene's
  e.draw = gpu::createGraphicsPipeline(c.gpu.device, e.drawLayout, desc, cb);
  return e.draw;
}

uint32_t groups(uint32_t count) { return (count + kLocalSize - 1) / kLocalSize; }

}  // namespace

EdgeOptions edgeOptions(const SpecularContextDesc& desc) {
  EdgeOptions options;
  if (desc.edges != SPECULAR_EDGES_CLIP_AND_REFINE && desc.edges != SPECULAR_EDGES_CLIP &&
      desc.edges != SPECULAR_EDGES_VERTICES)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.edges " + std::to_string(int(desc.edges)) + " is unknown");
  options.mode = desc.edges;
  if (desc.refineLevels != 0) options.refineLevels = desc.refineLevels;
  if (desc.refinePixels != 0.0f) options.refinePixels = desc.refinePixels;
  if (options.refineLevels > 8)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.refineLevels " + std::to_string(options.refineLevels) + " is not in 1..8");
  if (!(options.refinePixels > 0.0f && options.refinePixels <= 100.0f))
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.refinePixels " + std::to_string(options.refinePixels) + " is not in (0, 100]");
  return options;
}

uint64_t edgeSlots(uint32_t indexCount) { return uint64_t(indexCount) + SPEC_EDGE_SLACK_VERTICES; }

void createEdgeLayouts(SpecularContext_T& c) {
  EdgePipelines& e = c.edgePipelines;
  const VkDevice device = c.gpu.device;
  const VkAllocationCallbacks* cb = e.callbacks = c.desc.allocationCallbacks;
  const gpu::DescriptorBinding bindings[] = {
      {SPEC_EDGE_RESULTS, kStorage, kCompute},   {SPEC_EDGE_LOCAL, kStorage, kCompute},
      {SPEC_EDGE_INSTANCES, kStorage, kCompute}, {SPEC_EDGE_COMPACTED, kStorage, kCompute},
      {SPEC_EDGE_COMMANDS, kStorage, kCompute},  {SPEC_EDGE_VERTICES, kStorage, kCompute},
      {SPEC_EDGE_DRAWS, kStorage, kCompute},     {SPEC_EDGE_PARAMS, kStorage, kCompute},
      {SPEC_EDGE_WORK, kStorage, kCompute},      {SPEC_EDGE_DISPATCH, kStorage, kCompute},
      {SPEC_EDGE_STATS, kStorage, kCompute}};
  e.set = gpu::createDescriptorSetLayout(device, bindings, cb);
  // The patch cube is written and read for a patch entry alone.
  const gpu::DescriptorBinding cube[] = {{SPEC_EDGE_CUBE, kSampled, kCompute},
                                         {SPEC_EDGE_PATCH_CUBE, kStorageImage, kCompute}};
  e.cubeSet = gpu::createDescriptorSetLayout(device, cube, cb);
  const gpu::DescriptorBinding vertices{SPEC_EDGE_DRAW_VERTICES, kStorage, VK_SHADER_STAGE_VERTEX_BIT};
  e.drawVertices = gpu::createDescriptorSetLayout(device, {&vertices, 1}, cb);
  const VkDescriptorSetLayout computeSets[] = {c.pipelines.meshSet, e.set, e.cubeSet};
  const VkPushConstantRange computePush{kCompute, 0, sizeof(gpu_shared::HostComputePush)};
  e.computeLayout = gpu::createPipelineLayout(device, computeSets, {&computePush, 1}, cb);
  const VkDescriptorSetLayout drawSets[] = {c.pipelines.meshSet, c.pipelines.drawSet,
                                            c.pipelines.textureSet, e.drawVertices};
  const VkPushConstantRange drawPush{kGraphics, 0, sizeof(gpu_shared::HostDrawPush)};
  e.drawLayout = gpu::createPipelineLayout(device, drawSets, {&drawPush, 1}, cb);
}

void destroyEdgePipelines(VkDevice device, EdgePipelines& e) {
  const VkAllocationCallbacks* cb = e.callbacks;
  for (auto& bySide : e.compute)
    for (VkPipeline pipeline : bySide)
      if (pipeline) vkDestroyPipeline(device, pipeline, cb);
  for (VkPipeline pipeline : e.patchCompute)
    if (pipeline) vkDestroyPipeline(device, pipeline, cb);
  if (e.draw) vkDestroyPipeline(device, e.draw, cb);
  if (e.classify) vkDestroyPipeline(device, e.classify, cb);
  if (e.computeLayout) vkDestroyPipelineLayout(device, e.computeLayout, cb);
  if (e.drawLayout) vkDestroyPipelineLayout(device, e.drawLayout, cb);
  for (VkDescriptorSetLayout layout : {e.set, e.cubeSet, e.drawVertices})
    if (layout) vkDestroyDescriptorSetLayout(device, layout, cb);
  e = EdgePipelines{};
}

std::vector<EdgeSets> bindEdges(SpecularContext_T& c, const FramePlan& plan) {
  std::vector<EdgeSets> sets;
  if (c.edges.mode == SPECULAR_EDGES_VERTICES) return sets;
  const SpecularFrameDesc& f = *plan.frame;
  FrameSlot& slot = c.slots[plan.slotIndex];
  auto* draws = static_cast<VkDrawIndirectCommand*>(slot.initialEdgeDraws.mapped);
  auto* dispatches = static_cast<glm::uvec4*>(slot.initialEdgeDispatch.mapped);
  for (uint32_t i = 0; i < f.instanceCount; ++i) {
    draws[i] = {0, 1, plan.drawn[i].edgeFirst, i};
    dispatches[i] = {0, 1, 1, 0};
  }
  const VkDevice device = c.gpu.device;
  const EdgePipelines& e = c.edgePipelines;
  sets.resize(plan.reflectors.size());
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    const PlannedReflector& x = plan.reflectors[r];
    if (!x.onScreen) continue;
    const SlotReflector& buffers = slot.reflectors[r];
    gpu_shared::HostEdgeParams params{};
    params.solver = x.params;
    params.localToWorld = x.cubeMap ? x.localToWorld : glm::mat4(1.0f);
    params.worldToLocal = x.cubeMap ? x.worldToLocal : glm::mat4(1.0f);
    params.lengthScale = x.cubeMap ? x.scale : 1.0f;
    params.viewProjection = plan.viewProjection;
    params.extent = glm::vec2(float(f.extent.width), float(f.extent.height));
    params.refinePixels = c.edges.refinePixels;
    params.refineLevels = c.edges.mode == SPECULAR_EDGES_CLIP_AND_REFINE ? c.edges.refineLevels : 0;
    params.bisections = laterPatch(x) ? kPatchBisections : kBisections;
    params.minChordPixels = kMinChordInRefinePixels * c.edges.refinePixels;
    params.cullTriangles = x.cullTriangles ? 1u : 0u;
    params.screenRect = rectCorners(x.screenRect);
    params.patchBit = laterPatch(x) ? 1u << (x.patch - 1) : 0u;
    params.cutReach = laterPatch(x) ? kPatchCutReach : 0.0f;
    std::memcpy(buffers.edgeParams.mapped, &params, sizeof(params));

    EdgeSets& s = sets[r];
    s.pass = gpu::allocateDescriptorSet(device, slot.pool, e.set);
    gpu::DescriptorWriter(s.pass)
        .buffer(SPEC_EDGE_RESULTS, kStorage, buffers.results.buffer)
        .buffer(SPEC_EDGE_LOCAL, kStorage, buffers.local.buffer)
        .buffer(SPEC_EDGE_INSTANCES, kStorage, slot.instances.buffer)
        .buffer(SPEC_EDGE_COMPACTED, kStorage, buffers.compacted.buffer)
        .buffer(SPEC_EDGE_COMMANDS, kStorage, buffers.commands.buffer)
        .buffer(SPEC_EDGE_VERTICES, kStorage, buffers.edgeVertices.buffer)
        .buffer(SPEC_EDGE_DRAWS, kStorage, buffers.edgeDraws.buffer)
        .buffer(SPEC_EDGE_PARAMS, kStorage, buffers.edgeParams.buffer)
        .buffer(SPEC_EDGE_WORK, kStorage, buffers.edgeWork.buffer)
        .buffer(SPEC_EDGE_DISPATCH, kStorage, buffers.edgeDispatch.buffer)
        .buffer(SPEC_EDGE_STATS, kStorage, buffers.edgeStats.buffer)
        .update(device);
    if (x.cubeMap) {
      s.cube = gpu::allocateDescriptorSet(device, slot.pool, e.cubeSet);
      gpu::DescriptorWriter writer(s.cube);
      writer.image(SPEC_EDGE_CUBE, kSampled, x.shape->cube.image.view,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, x.shape->cube.sampler);
      if (laterPatch(x)) writer.image(SPEC_EDGE_PATCH_CUBE, kStorageImage, x.shape->patches->layers, VK_IMAGE_LAYOUT_GENERAL);
      writer.update(device);
    }
    s.draw = gpu::allocateDescriptorSet(device, slot.pool, e.drawVertices);
    gpu::DescriptorWriter(s.draw)
        .buffer(SPEC_EDGE_DRAW_VERTICES, kStorage, buffers.edgeVertices.buffer)
        .update(device);
  }
  return sets;
}

void addMissingEdgePipelines(SpecularContext_T& c, const FramePlan& plan,
                             std::vector<std::function<void()>>& tasks) {
  if (c.edges.mode == SPECULAR_EDGES_VERTICES) return;
  EdgePipelines& e = c.edgePipelines;
  bool any = false;
  std::set<std::tuple<uint32_t, uint32_t, bool>> kinds;
  for (const PlannedReflector& x : plan.reflectors) {
    if (!x.onScreen) continue;
    any = true;
    const uint32_t kind = x.params.kinds.y, side = x.params.kinds.z;
    if (!e.compute[kind][side] && kinds.insert({kind, side, false}).second)
      tasks.push_back([&c, kind, side] { workPipeline(c, kind, side, false); });
    // A split shape's patches are planned later (addPatchReflectors).
    if (x.shape && x.shape->patches && !e.patchCompute[side] && kinds.insert({kind, side, true}).second)
      tasks.push_back([&c, kind, side] { workPipeline(c, kind, side, true); });
  }
  if (!any) return;
  if (!e.classify)
    tasks.push_back([&c] { computePipeline(c, c.edgePipelines.classify, spv_host_edges_classify_comp, nullptr); });
  if (!e.draw) tasks.push_back([&c] { drawPipeline(c); });
}

void recordEdgeDrawReset(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                         uint32_t reflector) {
  const FrameSlot& slot = c.slots[plan.slotIndex];
  const uint32_t instances = plan.frame->instanceCount;
  const VkBufferCopy draws{0, 0, instances * sizeof(VkDrawIndirectCommand)};
  vkCmdCopyBuffer(cmd, slot.initialEdgeDraws.buffer, slot.reflectors[reflector].edgeDraws.buffer, 1,
                  &draws);
  const VkBufferCopy dispatches{0, 0, instances * sizeof(glm::uvec4)};
  vkCmdCopyBuffer(cmd, slot.initialEdgeDispatch.buffer,
                  slot.reflectors[reflector].edgeDispatch.buffer, 1, &dispatches);
  vkCmdFillBuffer(cmd, slot.reflectors[reflector].edgeStats.buffer, 0, sizeof(SpecularEdgeStats), 0);
}

void recordEdgePass(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                    uint32_t reflector, const EdgeSets& sets) {
  const PlannedReflector& x = plan.reflectors[reflector];
  const EdgePipelines& e = c.edgePipelines;
  const VkBuffer dispatches = c.slots[plan.slotIndex].reflectors[reflector].edgeDispatch.buffer;
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, e.computeLayout, 1, 1, &sets.pass, 0,
                          nullptr);
  if (sets.cube)
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, e.computeLayout, 2, 1, &sets.cube,
                            0, nullptr);
  // Each other instance's triangles sorted, then the listed ones worked through.
  for (const bool listed : {false, true}) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE,
                      listed ? madeWorkPipeline(e, x) : e.classify);
    for (uint32_t i = 0; i < plan.frame->instanceCount; ++i) {
      if (i == x.host->instance || !x.solves[i]) continue;  // not in itself, nor what it cannot show
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, e.computeLayout, 0, 1,
                              &plan.instanceMeshSets[i], 0, nullptr);
      gpu_shared::HostComputePush push{};
      push.instance = i;
      push.command = i;
      vkCmdPushConstants(cmd, e.computeLayout, kCompute, 0, sizeof(push), &push);
      if (listed)
        vkCmdDispatchIndirect(cmd, dispatches, i * sizeof(glm::uvec4));
      else
        vkCmdDispatch(cmd, groups(plan.drawn[i].triangleCount), 1, 1);
    }
    if (!listed)
      gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                         VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT |
                             VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  }
}

void recordEdgeDraws(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                     uint32_t reflector, const EdgeSets& sets, const gpu_shared::HostDrawPush& push,
                     uint32_t stencilReference) {
  const PlannedReflector& x = plan.reflectors[reflector];
  const EdgePipelines& e = c.edgePipelines;
  const FrameSlot& slot = c.slots[plan.slotIndex];
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, e.draw);
  vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, stencilReference);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, e.drawLayout, 3, 1, &sets.draw, 0,
                          nullptr);
  for (uint32_t i = 0; i < plan.frame->instanceCount; ++i) {
    if (i == x.host->instance) continue;
    const VkDescriptorSet instanceSets[] = {plan.instanceMeshSets[i], x.drawSet,
                                            plan.instanceTextureSets[i]};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, e.drawLayout, 0, 3, instanceSets,
                            0, nullptr);
    vkCmdPushConstants(cmd, e.drawLayout, kGraphics, 0, sizeof(push), &push);
    vkCmdDrawIndirect(cmd, slot.reflectors[reflector].edgeDraws.buffer,
                      i * sizeof(VkDrawIndirectCommand), 1, sizeof(VkDrawIndirectCommand));
  }
}

}  // namespace spec::reflection::api

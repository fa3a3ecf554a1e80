#include "reflection/api/patch_pass.h"

#include <algorithm>

#include "engine/gpu/barriers.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "host_mask_id_frag.spv.h"
#include "host_patches_comp.spv.h"
#include "host_reflector_vert.spv.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/frame_plan.h"
#include "reflection/api/reflector_patches.h"

namespace spec::reflection::api {

struct PatchPipelines {
  VkDevice device = VK_NULL_HANDLE;
  const VkAllocationCallbacks* callbacks = nullptr;
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  // The mask from ids: each patch's triangles, depth tested, writing its
  // stencil value (the dynamic reference) where the id is the reflector's.
  VkPipeline owners = VK_NULL_HANDLE;
  std::vector<VkDescriptorPool> slotPools;  // per frame slot, reset by its next frame
  std::vector<uint32_t> slotPoolSets;       // sets each pool holds

  ~PatchPipelines() {
    for (VkDescriptorPool pool : slotPools)
      if (pool) vkDestroyDescriptorPool(device, pool, callbacks);
    for (VkPipeline p : {pipeline, owners})
      if (p) vkDestroyPipeline(device, p, callbacks);
    if (layout) vkDestroyPipelineLayout(device, layout, callbacks);
    if (set) vkDestroyDescriptorSetLayout(device, set, callbacks);
  }
};

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kStorageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
constexpr uint32_t kLocalSize = 64;  // host_patches.comp
// The later patches' warm solves' iterations. From a start within 25 degrees of the
// mirror normal (host_patches.comp) Newton's steps converge in a few, or wander
// off the patch, where the filter drops the answer anyway: on the built-in
// teapot at 512x512, 8 and the solver's 24 give the same picture to within
// the runs' own spread (mean FLIP over the teapot's body against the Embree
// reference 0.0441 to 0.0443 with 8, 0.0443 with 24), and 8 cuts the solve
// stage of every reflection from a median of 171 to 150 ms on lavapipe (4
// alternating runs of `specular_passes_timing 512 5` each).
constexpr uint32_t kPatchSolveIterations = 8;
// Each invocation of a workgroup reads one of the patch's candidates (host_patches.comp).
static_assert(kLocalSize == kPatchCandidates);

struct PatchPush {
  glm::vec4 eye;
  glm::vec4 origin;
  uint32_t first, end, patchIndex, mode;
  uint32_t candidateFirst, candidateCount, unused0, unused1;
};

PatchPipelines& pipelines(SpecularContext_T& c) {
  if (c.patchPipelines) return *c.patchPipelines;
  auto p = std::make_shared<PatchPipelines>();
  p->device = c.gpu.device;
  p->callbacks = c.desc.allocationCallbacks;
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  const gpu::DescriptorBinding bindings[] = {
      {0, kStorage, kCompute}, {1, kStorage, kCompute}, {2, kStorage, kCompute},
      {3, kStorageImage, kCompute}, {4, kStorage, kCompute}};
  p->set = gpu::createDescriptorSetLayout(p->device, bindings, p->callbacks);
  const VkPushConstantRange push{kCompute, 0, sizeof(PatchPush)};
  p->layout = gpu::createPipelineLayout(p->device, {&p->set, 1}, {&push, 1}, p->callbacks);
  VkShaderModule shader = gpu::createShaderModule(p->device, spv_host_patches_comp, p->callbacks);
  gpu::ScopeExit release([&] { vkDestroyShaderModule(p->device, shader, p->callbacks); });
  p->pipeline = gpu::createComputePipeline(p->device, p->layout, shader, nullptr, "main",
                                           c.desc.pipelineCache, p->callbacks);
  if (c.desc.maskSource == SPECULAR_MASK_SOURCE_ID_IMAGE) {
    VkShaderModule vertex = gpu::createShaderModule(p->device, spv_host_reflector_vert, p->callbacks);
    gpu::ScopeExit releaseVertex([&] { vkDestroyShaderModule(p->device, vertex, p->callbacks); });
    VkShaderModule ids = gpu::createShaderModule(p->device, spv_host_mask_id_frag, p->callbacks);
    gpu::ScopeExit releaseIds([&] { vkDestroyShaderModule(p->device, ids, p->callbacks); });
    gpu::GraphicsPipelineDesc desc = reflectedSceneState(c.desc.pipelineCache, c.depthStencilFormat);
    desc.vertexShader = vertex;
    desc.fragmentShader = ids;
    desc.colorWrite = false;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_REPLACE, 0);
    desc.stencilBack = desc.stencilFront;
    desc.dynamicStencilReference = true;
    p->owners = gpu::createGraphicsPipeline(p->device, c.pipelines.drawLayout, desc, p->callbacks);
  }
  p->slotPools.assign(c.desc.framesInFlight, VK_NULL_HANDLE);
  p->slotPoolSets.assign(c.desc.framesInFlight, 0);
  c.patchPipelines = p;
  return *p;
}

// The slot's pool, reset (its previous frame finished) and big enough.
VkDescriptorPool slotPool(PatchPipelines& p, uint32_t slot, uint32_t sets) {
  VkDescriptorPool& pool = p.slotPools[slot];
  if (pool && p.slotPoolSets[slot] < sets) {
    vkDestroyDescriptorPool(p.device, pool, p.callbacks);
    pool = VK_NULL_HANDLE;
  }
  if (!pool) {
    p.slotPoolSets[slot] = std::max(sets, 2u * p.slotPoolSets[slot]);
    const uint32_t n = p.slotPoolSets[slot];
    const VkDescriptorPoolSize sizes[] = {{kStorage, 4 * n}, {kStorageImage, n}};
    pool = gpu::createDescriptorPool(p.device, n, sizes, p.callbacks);
  } else {
    vkResetDescriptorPool(p.device, pool, 0);
  }
  return pool;
}

// The pass in `mode` (host_patches.comp) over the patches after the first
// (`first` false) or the first.
bool recordPass(VkCommandBuffer cmd, SpecularContext_T& c, const FramePlan& plan,
                const std::vector<VkDescriptorSet>& sets, const SolvedRuns& runs, uint32_t mode,
                bool first) {
  bool any = false;
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    const PlannedReflector& x = plan.reflectors[r];
    if (!x.patch || !x.solvesNow() || (x.patch == 1) != first) continue;
    const PatchPipelines& p = *c.patchPipelines;
    if (!any) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.pipeline);
    any = true;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout, 0, 1, &sets[r], 0, nullptr);
    PatchPush push{};
    push.eye = x.params.eye;
    push.origin = x.params.origin;
    push.patchIndex = x.patch - 1;
    push.mode = mode;
    push.candidateFirst = push.patchIndex * kPatchCandidates;
    push.candidateCount = kPatchCandidates;

    for (const auto& [first, end] : runs(x)) {
      push.first = first;
      push.end = end;
      vkCmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
      vkCmdDispatch(cmd, (end - first + kLocalSize - 1) / kLocalSize, 1, 1);
    }
  }
  return any;
}

// False when every candidate of patch k turns clearly away from the eye (a
// teapot's base seen from above): none of its pixels can be seen. The
// candidates sample the patch sparsely, hence the margin.
bool mayFaceTheEye(const ReflectorPatches& patches, uint32_t k, const glm::vec3& eye) {
  for (uint32_t j = 0; j < kPatchCandidates; ++j) {
    const glm::vec3 p(patches.cpuCandidates[2 * (k * kPatchCandidates + j)]);
    const glm::vec3 n(patches.cpuCandidates[2 * (k * kPatchCandidates + j) + 1]);
    if (glm::dot(n, glm::normalize(eye - p)) > -0.1f) return true;
  }
  return false;
}

// SPECULAR_SKIP_PATCH_UNREACHABLE (patch_reach.h): false when no piece of
// patch k of x can face the eye; else the instances that none of its pieces
// can reflect to the eye leave `solves`.
bool cullUnreachable(const FramePlan& plan, const PlannedReflector& x, const ReflectorPatches& patches, uint32_t k,
                     std::vector<uint8_t>& solves) {
  if (k >= patches.pieces.size() || patches.pieces[k].empty()) return true;
  const glm::vec3 eye(x.params.eye);
  std::vector<const PatchPiece*> facing;
  for (const PatchPiece& piece : patches.pieces[k])
    if (pieceMayFaceEye(piece, eye)) facing.push_back(&piece);
  if (facing.empty()) return false;
  const SpecularFrameDesc& f = *plan.frame;
  for (uint32_t i = 0; i < solves.size(); ++i) {
    if (!solves[i]) continue;
    const glm::vec4 world = worldBounds(*f.instances[i].mesh, plan.objectToWorld[i]);
    if (!(world.w > 0.0f)) continue;
    // The reflector's objectToWorld is a similarity of scale x.scale.
    const glm::vec4 ball(glm::vec3(x.worldToLocal * glm::vec4(glm::vec3(world), 1.0f)), world.w / x.scale);
    if (std::none_of(facing.begin(), facing.end(),
                     [&](const PatchPiece* piece) { return pieceMayReflect(*piece, eye, ball); }))
      solves[i] = 0;
  }
  return true;
}

}  // namespace

void addPatchReflectors(const SpecularContext_T& c, FramePlan& plan) {
  const bool cull = !(c.desc.disabledSkipRules & SPECULAR_SKIP_PATCH_UNREACHABLE);
  const uint32_t hostReflectors = uint32_t(plan.reflectors.size());
  for (uint32_t r = 0; r < hostReflectors; ++r) {
    PlannedReflector& x = plan.reflectors[r];
    const ReflectorPatches* patches = x.shape->patches.get();
    // A frame's mesh other than the shape's: its triangles are not the ones split.
    if (!x.onScreen || !patches || x.host->mesh != patches->source) continue;
    gpu_shared::HostInstance sorted = plan.drawn[x.drawEntry];
    sorted.indexOffset = 0;
    sorted.index16 = 0;
    x.drawEntry = uint32_t(plan.drawn.size());
    plan.drawn.push_back(sorted);
    const glm::vec3 eye(x.params.eye);  // the reflector's own space
    const glm::mat4 objectToWorld = plan.objectToWorld[x.host->instance];  // x moves with the pushes below
    for (uint32_t k = patches->count; k-- > 0;) {
      if (k > 0 && !mayFaceTheEye(*patches, k, eye)) continue;
      PlannedReflector entry = plan.reflectors[r];
      if (k > 0 && cull && !cullUnreachable(plan, entry, *patches, k, entry.solves)) continue;
      // With the outside-rect rule (cullTriangles), a later patch renders
      // and culls to its own rectangle, and one off screen is not planned.
      // Patch 0 keeps the reflector's: the others start from its answers and
      // reuse the back faces it draws.
      if (k > 0 && entry.cullTriangles) {
        entry.screenRect = patchScreenRect(plan.worldToPixels() * objectToWorld, patches->lower[k],
                                           patches->upper[k], entry.screenRect);
        if (entry.screenRect.extent.width == 0) continue;
      }
      entry.patch = k + 1;
      entry.maskFirstIndex = 3 * patches->firstTriangle[k];
      entry.maskIndexCount = 3 * patches->triangleCount[k];
      if (k == 0) plan.reflectors[r] = entry;
      else plan.reflectors.push_back(entry);
    }
  }
}

std::vector<VkDescriptorSet> bindPatches(SpecularContext_T& c, FramePlan& plan) {
  std::vector<VkDescriptorSet> sets(plan.reflectors.size(), VK_NULL_HANDLE);
  uint32_t needed = 0;
  for (const PlannedReflector& x : plan.reflectors) needed += x.patch && x.solvesNow() ? 1 : 0;
  if (needed == 0) return sets;
  PatchPipelines& p = pipelines(c);
  const VkDescriptorPool pool = slotPool(p, plan.slotIndex, needed);
  const FrameSlot& slot = c.slots[plan.slotIndex];
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    PlannedReflector& x = plan.reflectors[r];
    if (!x.patch || !x.solvesNow()) continue;
    uint32_t first = r;  // the reflector's patch 0: the host's entry
    while (first > 0 && !(plan.reflectors[first].host == x.host && plan.reflectors[first].patch == 1)) --first;
    sets[r] = gpu::allocateDescriptorSet(p.device, pool, p.set);
    const ReflectorPatches& patches = *x.shape->patches;
    gpu::DescriptorWriter(sets[r])
        .buffer(0, kStorage, slot.reflectors[r].local.buffer)
        .buffer(1, kStorage, slot.reflectors[r].results.buffer)
        .buffer(2, kStorage, patches.candidates.buffer)
        .image(3, kStorageImage, patches.layers, VK_IMAGE_LAYOUT_GENERAL)
        // Patch 0 itself never reads it: a buffer its filter does not write.
        .buffer(4, kStorage, first == r ? patches.candidates.buffer : slot.reflectors[first].results.buffer)
        .update(p.device);
  }
  return sets;
}

void recordPatchSolves(VkCommandBuffer cmd, SpecularContext_T& c, const FramePlan& plan,
                       const std::vector<VkDescriptorSet>& sets, const SolvedRuns& runs,
                       const SolveWhere& solveWhere) {
  const auto barrier = [cmd] {
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  };
  // The later patches' sets hold patch 0's answers: every pass over them
  // comes before a pass that rewrites patch 0's, with a barrier between.
  const bool later = recordPass(cmd, c, plan, sets, runs, 0, false);
  if (later) barrier();
  // Then patch 0's second start (rewriting the answers the first pass read),
  // also when no later patch is planned (all off screen or facing away): its
  // arc start can still end on theirs.
  if (!recordPass(cmd, c, plan, sets, runs, 2, true)) return;
  barrier();
  // The start passes' directions are warm starts. Patch 0 keeps the solver's
  // iterations: capped too, its solves from candidates dropped vertices that
  // converge late, and holes opened (mean FLIP 0.0443 to 0.0468).
  solveWhere([](const PlannedReflector& x) { return x.patch == 1; }, SPEC_SOLVER_WARM_USE, 0);
  solveWhere([](const PlannedReflector& x) { return x.patch >= 2; }, SPEC_SOLVER_WARM_USE, kPatchSolveIterations);
  barrier();
  if (later) {
    recordPass(cmd, c, plan, sets, runs, 1, false);
    barrier();
  }
  recordPass(cmd, c, plan, sets, runs, 1, true);
  barrier();
}

std::vector<uint32_t> patchEntries(const FramePlan& plan, uint32_t first) {
  std::vector<uint32_t> entries;
  for (uint32_t r = first; r < plan.reflectors.size(); ++r) {
    const PlannedReflector& x = plan.reflectors[r];
    if (x.patch && x.host == plan.reflectors[first].host) entries.push_back(r);
  }
  return entries;
}

void recordPatchMaskFromIds(VkCommandBuffer cmd, SpecularContext_T& c, const FramePlan& plan, uint32_t first) {
  const PatchPipelines& p = pipelines(c);
  const PlannedReflector& x = plan.reflectors[first];
  const ReflectorPatches& patches = *x.shape->patches;
  // Stencil 0 (no planned patch) on the pixels of a patch that is not planned.
  std::vector<uint32_t> reference(patches.count, 0);
  for (uint32_t r : patchEntries(plan, first)) reference[plan.reflectors[r].patch - 1] = plan.reflectors[r].patch;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.owners);
  for (uint32_t k = 0; k < patches.count; ++k) {
    vkCmdSetStencilReference(cmd, VK_STENCIL_FACE_FRONT_AND_BACK, reference[k]);
    vkCmdDraw(cmd, 3 * patches.triangleCount[k], 1, 3 * patches.firstTriangle[k], 0);
  }
  // The reflected scene tests its own depth: cleared, the stencil kept.
  VkClearAttachment clear{};
  clear.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
  clear.clearValue.depthStencil = {1.0f, 0};
  const VkClearRect rect{x.screenRect, 0, 1};  // the render area
  vkCmdClearAttachments(cmd, 1, &clear, 1, &rect);
}

}  // namespace spec::reflection::api

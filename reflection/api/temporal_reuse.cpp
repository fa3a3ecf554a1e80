#include "reflection/api/temporal_reuse.h"

#include <cstring>

#include <glm/glm.hpp>

namespace spec::reflection::api {
namespace {

bool sameBits(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

// The same vertices, numbered the same way, in the same buffers: the slot's
// positions and answers are those of this frame's vertices.
bool sameNumbering(const SolvedInputs& last, const FramePlan& plan, const PlannedReflector& x,
                   const SlotReflector& buffers) {
  const SpecularFrameDesc& f = *plan.frame;
  if (!last.valid || last.shape != x.shape || last.local != buffers.local.buffer ||
      last.results != buffers.results.buffer || last.meshes.size() != f.instanceCount)
    return false;
  for (uint32_t i = 0; i < f.instanceCount; ++i)
    if (last.meshes[i] != f.instances[i].mesh) return false;
  return true;
}

gpu_shared::SolverParams withoutFlags(gpu_shared::SolverParams params) {
  params.flags = 0;
  return params;
}

// Nothing that the solution depends on changed: the eye and view scale
// (params), the reflector's placement and every instance's.
bool unchanged(const SolvedInputs& last, const FramePlan& plan, const PlannedReflector& x) {
  const gpu_shared::SolverParams now = withoutFlags(x.params);
  if (!sameBits(&last.params, &now, sizeof(now)) ||
      !sameBits(&last.reflectorToWorld, &x.localToWorld, sizeof(glm::mat4)))
    return false;
  return sameBits(last.objectToWorld.data(), plan.objectToWorld.data(), plan.objectToWorld.size() * sizeof(glm::mat4));
}

// The eye, in the solve's space, moved less than the warm-start bound.
bool eyeMovedLittle(const SolvedInputs& last, const PlannedReflector& x) {
  const glm::vec3 eye(x.params.eye), before(last.params.eye), origin(x.params.origin);
  return glm::distance(eye, before) <= SPEC_SOLVER_WARM_MAX_MOTION * glm::distance(eye, origin);
}

}  // namespace

void planTemporalReuse(const SpecularContext_T& c, FramePlan& plan) {
  const bool warm = c.desc.warmStart && c.solver.kind == SolverKind::Robust;
  const FrameSlot& slot = c.slots[plan.slotIndex];
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    PlannedReflector& x = plan.reflectors[r];
    if (!x.onScreen) continue;
    const SlotReflector& buffers = slot.reflectors[r];
    const bool numbered = sameNumbering(buffers.solved, plan, x, buffers);
    x.reuseSolution = c.desc.reuseStaticSolutions && numbered && !plan.frame->verticesChanged &&
                      unchanged(buffers.solved, plan, x);
    x.trackMotion = warm && numbered && !x.reuseSolution;
    if (warm) x.params.flags |= SPEC_SOLVER_WARM_KEEP;
    // On a sphere the arc start is the answer in the limit (Ofek) and a
    // start closer than the last frame's: on the demo's concave mirror a
    // warm start took 1.6 iterations per vertex where the arc took 0.8.
    const bool sphere = x.params.kinds.y == SPEC_REFLECTOR_SPHERE;
    if (x.trackMotion && !sphere && eyeMovedLittle(buffers.solved, x)) x.params.flags |= SPEC_SOLVER_WARM_USE;
  }
}

void rememberSolves(SpecularContext_T& c, const FramePlan& plan) {
  FrameSlot& slot = c.slots[plan.slotIndex];
  const SpecularFrameDesc& f = *plan.frame;
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    const PlannedReflector& x = plan.reflectors[r];
    if (!x.solvesNow()) continue;
    SlotReflector& buffers = slot.reflectors[r];
    SolvedInputs& last = buffers.solved;
    last.valid = true;
    last.local = buffers.local.buffer;
    last.results = buffers.results.buffer;
    last.shape = x.shape;
    last.reflectorToWorld = x.localToWorld;
    last.meshes.assign(f.instanceCount, nullptr);
    for (uint32_t i = 0; i < f.instanceCount; ++i) last.meshes[i] = f.instances[i].mesh;
    last.objectToWorld = plan.objectToWorld;
    last.params = withoutFlags(x.params);
  }
}

}  // namespace spec::reflection::api

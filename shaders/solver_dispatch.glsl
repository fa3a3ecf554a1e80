// The solver's entry point, shared by solver_analytic.comp and
// solver_cube_map.comp (included after the buffers, the push constant and
// solver_warm_start.glsl): one invocation per scene vertex.

// The kinds as specialization constants, one pipeline each: llvmpipe runs both
// sides of a branch under a lane mask, so a branch on a push constant would
// cost every vertex both solvers and every reflector evaluation.
layout(constant_id = 0) const uint kSolverKind = SPEC_SOLVER_ROBUST;
layout(constant_id = 1) const uint kReflectorKind = kDefaultReflectorKind;
layout(constant_id = 2) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;
// Lane grouping (SPECULAR_SKIP_LANE_GROUPING): the workgroup first answers
// the vertices that need no iteration, then packs the others into its first
// invocations, so that lanes leaving at once do not run beside iterating ones.
layout(constant_id = 3) const bool kGroupLanes = false;

shared uint pendingCount;
shared uint pending[gl_WorkGroupSize.x];

void main() {
  uint i = params.counts.y + gl_GlobalInvocationID.x;
  SolverParams p = params;
  p.kinds.xyz = uvec3(kSolverKind, kReflectorKind, kMirrorSide);
  if (!kGroupLanes) {
    if (i < params.counts.x) results[i] = solveVertexWarm(p, results[i], vertices[i]);
    return;
  }
  if (gl_LocalInvocationIndex == 0u) pendingCount = 0u;
  barrier();
  if (i < params.counts.x) {
    SolverResult decided = solveVertexFrom(p, vertices[i].xyz, vec3(0.0f), true);
    if (decided.status == SPEC_SOLVER_PENDING) {
      pending[atomicAdd(pendingCount, 1u)] = i;
    } else {
      keepWarmStart(p, decided);
      results[i] = decided;
    }
  }
  barrier();
  if (gl_LocalInvocationIndex < pendingCount) {
    uint j = pending[gl_LocalInvocationIndex];
    results[j] = solveVertexWarm(p, results[j], vertices[j]);
  }
}

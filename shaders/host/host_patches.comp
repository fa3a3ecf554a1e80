#version 460
#extension GL_GOOGLE_include_directive : require
// Several reflections per vertex (reflection/api/patch_pass.h), in the
// reflector's own space, one invocation per vertex of a solved range:
// mode 0 (the patches after the first, after patch 0's solve) writes the
// start of the patch's solve as a warm start (status converged, its direction
// in reserved0/1, the vertex's motion 0), or skips a vertex that cannot
// reflect there; mode 2 (patch 0, after mode 0) writes patch 0's second
// start; mode 1 turns an answer whose point is not on the patch, one that ran
// out of iterations, and a skipped vertex, into no reflection.
layout(local_size_x = 64) in;

// The solver's header for its types and octahedral map (nothing here samples r).
#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
vec4 sampleReflectorCube(vec3 d) { return vec4(1.0f, 0.0f, 0.0f, 0.0f); }
#include "shared/solver.h"

layout(push_constant) uniform Push {
  vec4 eye;     // xyz: E
  vec4 origin;  // xyz: O
  uint first;   // the range of vertices
  uint end;
  uint patchIndex;
  uint mode;
  uint candidateFirst;
  uint candidateCount;
  uint unused0;
  uint unused1;
} push;

layout(std430, set = 0, binding = 0) buffer Local { vec4 local[]; };
layout(std430, set = 0, binding = 1) buffer Results { SolverResult results[]; };
// Per candidate: (P, patch), (n, 0).
layout(std430, set = 0, binding = 2) readonly buffer Candidates { vec4 candidates[]; };
layout(set = 0, binding = 3, r32ui) uniform readonly uimage2DArray patchCube;
// The answers of patch 0's solve (before its filter), for the other patches' starts.
layout(std430, set = 0, binding = 4) readonly buffer FirstPatch { SolverResult firstPatch[]; };

#include "solver_warm_start.glsl"

#include "host_patch_cube.glsl"

// The cosine between a candidate's normal and the half vector of E and V
// below which the vertex has no reflection on the patch to look for: 25
// degrees, more than the normals turn between neighbouring candidates on the
// teapot's patches.
const float kSkipBelow = 0.906;

// The solve of vertex i starts from direction d about O (a warm start: status
// converged, d in reserved0/1, the vertex's motion 0).
void startFrom(uint i, vec3 d) {
  vec2 oct = octahedralEncode(d);
  results[i].status = SPEC_SOLVER_CONVERGED;
  results[i].reserved0 = floatBitsToUint(oct.x);
  results[i].reserved1 = floatBitsToUint(oct.y);
  local[i].w = 0.0;
}

// Vertex i (at v) is not solved: the solver turns a vertex with a NaN
// coordinate away at once (invalid input); its x waits in w for the filter
// to put back.
void skip(uint i, vec3 v) { local[i] = vec4(uintBitsToFloat(0x7fc00000u), v.yz, v.x); }

// The patch's candidates, read once per workgroup (one per invocation: as
// many as the workgroup's size): each with the way to the eye, which is the
// same for every vertex, and whether its normal faces the eye (w 1).
shared vec3 candidateP[gl_WorkGroupSize.x];
shared vec3 candidateN[gl_WorkGroupSize.x];
shared vec4 candidateToE[gl_WorkGroupSize.x];

void loadCandidates() {
  uint c = gl_LocalInvocationID.x;
  if (c < push.candidateCount) {
    vec3 p = candidates[2u * (push.candidateFirst + c)].xyz;
    vec3 n = candidates[2u * (push.candidateFirst + c) + 1u].xyz;
    vec3 toE = normalize(push.eye.xyz - p);
    candidateP[c] = p;
    candidateN[c] = n;
    candidateToE[c] = vec4(toE, dot(n, toE) > 0.0 ? 1.0 : 0.0);
  }
  barrier();
}

// The start from the patch's candidate whose normal is nearest the half
// vector of E and V, or no solve when no candidate's normal is near a mirror
// direction.
void startFromCandidates(uint i, vec3 v) {
  float best = -2.0;
  vec3 start = vec3(0.0);
  for (uint c = 0u; c < push.candidateCount; ++c) {
    if (candidateToE[c].w == 0.0) continue;  // turned away from the eye
    vec3 p = candidateP[c];
    vec3 n = candidateN[c];
    vec3 toE = candidateToE[c].xyz;
    vec3 toV = normalize(v - p);
    if (dot(n, toV) <= 0.0) continue;
    float score = dot(normalize(toE + toV), n);
    if (score > best) {
      best = score;
      start = p;
    }
  }
  if (best < kSkipBelow) skip(i, v);
  else startFrom(i, normalize(start - push.origin.xyz));
}

void main() {
  if (push.mode != 1u) loadCandidates();  // before any invocation returns
  uint i = push.first + gl_GlobalInvocationID.x;
  if (i >= push.end) return;
  vec3 o = push.origin.xyz;
  uint bit = 1u << push.patchIndex;
  if (push.mode == 1u) {
    if (isnan(local[i].x)) {  // skipped by the start: its position back, no reflection
      local[i] = vec4(local[i].w, local[i].yz, 0.0);
      results[i].status = SPEC_SOLVER_NO_REFLECTION;
      return;
    }
    SolverResult r = results[i];
    bool answered = r.status == SPEC_SOLVER_CONVERGED || r.status == SPEC_SOLVER_MAX_ITERATIONS ||
                    r.status == SPEC_SOLVER_UNSTABLE;
    vec3 fromO = r.pointLength.xyz - o;
    // An answer on the patch whose solve ran out of iterations ends the
    // reflection too: the mesh's normals turn abruptly at the patch's border
    // (a crease), and a vertex whose reflection would fall on it has no
    // stationary point on either side, so the solver wanders along the crease.
    // Its triangles, dropped whole, left holes beside the border; ended
    // there, the edge pass cuts them where its probes still converge.
    if (answered && ((dot(fromO, fromO) > 0.0 && (patchesNear(normalize(fromO), 1) & bit) == 0u) ||
                     r.status == SPEC_SOLVER_MAX_ITERATIONS))
      results[i].status = SPEC_SOLVER_NO_REFLECTION;
    return;
  }
  vec3 v = local[i].xyz;
  if (push.mode == 2u) {
    // Patch 0 again: its answer kept where it converged on the patch, else
    // a start from the patch's candidates (the arc start can end on another
    // patch's reflection while the vertex also reflects on this one).
    SolverResult r = results[i];
    vec3 fromO = r.pointLength.xyz - o;
    if (r.status == SPEC_SOLVER_CONVERGED && dot(fromO, fromO) > 0.0 &&
        (patchesNear(normalize(fromO), 1) & bit) != 0u)
      startFrom(i, normalize(fromO));
    else if (r.status == SPEC_SOLVER_INSIDE) skip(i, v);  // no reflection anywhere
    else if (r.status != SPEC_SOLVER_INVALID_INPUT) startFromCandidates(i, v);
    return;
  }
  // Patch 0's answer (from the solver's arc start) where it lies on this patch.
  SolverResult first = firstPatch[i];
  vec3 firstFromO = first.pointLength.xyz - o;
  if ((first.status == SPEC_SOLVER_CONVERGED || first.status == SPEC_SOLVER_MAX_ITERATIONS) &&
      dot(firstFromO, firstFromO) > 0.0 && (patchesNear(normalize(firstFromO), 0) & bit) != 0u)
    startFrom(i, normalize(firstFromO));
  else
    startFromCandidates(i, v);
}

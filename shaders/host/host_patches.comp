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
#include "shared/patch_start.h"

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
shared vec3 candidateMirror[gl_WorkGroupSize.x];  // patchMirror

// The vertices that search the candidates, in cells of 8 invocations (as
// llvmpipe runs them in step): per invocation its V (w 1 when it searches),
// and per cell the candidates that may reach the skip score for a vertex of
// the cell's ball (patchCandidateMayStart), two words of bits. A vertex
// scores only those, in the same order: the same best candidate where one
// reaches the skip score, and none where none does. On the built-in scene's
// vertices a cell keeps 7% of a patch's candidates (the teapot's patches,
// its cameras' eyes and random ones).
const uint kCellSize = 8u;
const uint kCells = gl_WorkGroupSize.x / kCellSize;
shared vec4 searching[gl_WorkGroupSize.x];
shared uint cellCandidates[2u * kCells];

// Before the first barrier: the invocation's candidate, its vertex, and its
// cell's bits cleared.
void share(vec3 v, bool searches) {
  uint c = gl_LocalInvocationID.x;
  if (c < push.candidateCount) {
    vec3 p = candidates[2u * (push.candidateFirst + c)].xyz;
    vec3 n = candidates[2u * (push.candidateFirst + c) + 1u].xyz;
    vec3 toE = normalize(push.eye.xyz - p);
    candidateP[c] = p;
    candidateN[c] = n;
    candidateToE[c] = vec4(toE, dot(n, toE) > 0.0 ? 1.0 : 0.0);
    candidateMirror[c] = patchMirror(n, toE);
  }
  searching[c] = vec4(v, searches ? 1.0 : 0.0);
  if (c % kCellSize == 0u) {
    cellCandidates[2u * (c / kCellSize)] = 0u;
    cellCandidates[2u * (c / kCellSize) + 1u] = 0u;
  }
  barrier();
}

// The ball round the cell's searching vertices (w < 0: none searches).
vec4 cellBall(uint cell) {
  vec3 lower = vec3(3.0e38), upper = vec3(-3.0e38);
  for (uint j = 0u; j < kCellSize; ++j) {
    vec4 s = searching[cell * kCellSize + j];
    if (s.w == 0.0) continue;
    lower = min(lower, s.xyz);
    upper = max(upper, s.xyz);
  }
  if (lower.x > upper.x) return vec4(0.0, 0.0, 0.0, -1.0);
  return vec4(0.5 * (lower + upper), 0.5 * length(upper - lower));
}

// Each invocation of a cell tests every kCellSize-th candidate against the
// cell's ball; then a barrier.
void markCellCandidates() {
  uint cell = gl_LocalInvocationID.x / kCellSize;
  vec4 ball = cellBall(cell);
  if (ball.w >= 0.0) {
    for (uint c = gl_LocalInvocationID.x % kCellSize; c < push.candidateCount; c += kCellSize) {
      if (candidateToE[c].w == 0.0) continue;  // turned away from the eye
      if (patchCandidateMayStart(candidateP[c], candidateN[c], candidateMirror[c], ball))
        atomicOr(cellCandidates[2u * cell + c / 32u], 1u << (c % 32u));
    }
  }
  barrier();
}

// The start from the patch's candidate whose normal is nearest the half
// vector of E and V, or no solve when no candidate's normal is near a mirror
// direction (after markCellCandidates).
void startFromCandidates(uint i, vec3 v) {
  uint cell = gl_LocalInvocationID.x / kCellSize;
  float best = -2.0;
  vec3 start = vec3(0.0);
  for (uint word = 0u; word < 2u; ++word) {
    for (uint bits = cellCandidates[2u * cell + word]; bits != 0u; bits &= bits - 1u) {
      uint c = 32u * word + uint(findLSB(bits));
      float score = patchStartScore(candidateP[c], candidateN[c], candidateToE[c].xyz, v);
      if (score > best) {
        best = score;
        start = candidateP[c];
      }
    }
  }
  if (best < SPEC_PATCH_SKIP_BELOW) skip(i, v);
  else startFrom(i, normalize(start - push.origin.xyz));
}

// True for a vertex at a finite V; one at infinity or NaN scores no
// candidate and is skipped here (it would spoil its cell's ball).
bool searchesCandidates(uint i, vec3 v) {
  if (any(isnan(v)) || any(isinf(v))) {
    skip(i, v);
    return false;
  }
  return true;
}

// Mode 0 or 2: writes vertex i's start where it needs no candidate; true
// where it does.
bool startWithoutCandidates(uint i, vec3 v) {
  vec3 o = push.origin.xyz;
  uint bit = 1u << push.patchIndex;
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
    else if (r.status != SPEC_SOLVER_INVALID_INPUT) return searchesCandidates(i, v);
    return false;
  }
  // Patch 0's answer (from the solver's arc start) where it lies on this patch.
  SolverResult first = firstPatch[i];
  vec3 firstFromO = first.pointLength.xyz - o;
  if ((first.status == SPEC_SOLVER_CONVERGED || first.status == SPEC_SOLVER_MAX_ITERATIONS) &&
      dot(firstFromO, firstFromO) > 0.0 && (patchesNear(normalize(firstFromO), 0) & bit) != 0u) {
    startFrom(i, normalize(firstFromO));
    return false;
  }
  return searchesCandidates(i, v);
}

// Mode 1: vertex i's answer on the patch, or no reflection.
void keepOnPatch(uint i) {
  if (isnan(local[i].x)) {  // skipped by the start: its position back, no reflection
    local[i] = vec4(local[i].w, local[i].yz, 0.0);
    results[i].status = SPEC_SOLVER_NO_REFLECTION;
    return;
  }
  SolverResult r = results[i];
  bool answered = r.status == SPEC_SOLVER_CONVERGED || r.status == SPEC_SOLVER_MAX_ITERATIONS ||
                  r.status == SPEC_SOLVER_UNSTABLE;
  vec3 fromO = r.pointLength.xyz - push.origin.xyz;
  // An answer on the patch whose solve ran out of iterations ends the
  // reflection too: the mesh's normals turn abruptly at the patch's border
  // (a crease), and a vertex whose reflection would fall on it has no
  // stationary point on either side, so the solver wanders along the crease.
  // Its triangles, dropped whole, left holes beside the border; ended
  // there, the edge pass cuts them where its probes still converge.
  uint bit = 1u << push.patchIndex;
  if (answered && ((dot(fromO, fromO) > 0.0 && (patchesNear(normalize(fromO), 1) & bit) == 0u) ||
                   r.status == SPEC_SOLVER_MAX_ITERATIONS))
    results[i].status = SPEC_SOLVER_NO_REFLECTION;
}

void main() {
  uint i = push.first + gl_GlobalInvocationID.x;
  if (push.mode == 1u) {  // the same for the whole dispatch: no barrier skipped
    if (i < push.end) keepOnPatch(i);
    return;
  }
  vec3 v = i < push.end ? local[i].xyz : vec3(0.0);
  bool searches = i < push.end && startWithoutCandidates(i, v);
  share(v, searches);
  markCellCandidates();
  if (searches) startFromCandidates(i, v);
}

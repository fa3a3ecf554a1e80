#version 460
#extension GL_GOOGLE_include_directive : require
// The per-vertex reflection solver over a closed-form reflector (sphere or
// ellipsoid): one invocation per scene vertex, no texture. The algorithm is
// shared/solver.h, the same code as the C++ twin.
layout(local_size_x = 64) in;

#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
// Never called: this pipeline only runs analytic reflectors (SolverParams::kinds.y).
vec4 sampleReflectorCube(vec3 d) { return vec4(1.0f, 0.0f, 0.0f, 0.0f); }

#include "shared/solver.h"
#include "shared/solver_second.h"
#include "solver_warm_start.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { vec4 vertices[]; };  // xyz world
// Read too: the slot's last answers, for warm start (solver_warm_start.glsl).
layout(std430, set = 0, binding = 1) buffer Results { SolverResult results[]; };
layout(push_constant) uniform Push { SolverParams params; };

// The kinds as specialization constants, one pipeline each: llvmpipe runs both
// sides of a branch under a lane mask, so a branch on a push constant would
// cost every vertex both solvers and every reflector evaluation.
layout(constant_id = 0) const uint kSolverKind = SPEC_SOLVER_ROBUST;
layout(constant_id = 1) const uint kReflectorKind = SPEC_REFLECTOR_SPHERE;
layout(constant_id = 2) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;
// The second reflection of each vertex (SPEC_SOLVER_SECOND_IMAGE), its
// result holding the first before.
layout(constant_id = 3) const uint kSecondImage = 0u;

void main() {
  uint i = params.counts.y + gl_GlobalInvocationID.x;
  if (i >= params.counts.x) return;
  SolverParams p = params;
  p.kinds.xyz = uvec3(kSolverKind, kReflectorKind, kMirrorSide);
  if (kSecondImage != 0u) results[i] = solveSecondVertex(p, vertices[i].xyz, results[i]);
  else results[i] = solveVertexWarm(p, results[i], vertices[i]);  // flags 0: solveVertex
}

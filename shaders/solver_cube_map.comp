#version 460
#extension GL_GOOGLE_include_directive : require
// The per-vertex reflection solver over a reflector stored as an RGBA32F cube
// map of (r, grad r) around O: one textureLod per evaluation gives both.
layout(local_size_x = 64) in;

layout(set = 0, binding = 2) uniform samplerCube reflectorCube;

#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
vec4 sampleReflectorCube(vec3 d) { return textureLod(reflectorCube, d, 0.0f); }

#include "shared/solver.h"
#include "solver_warm_start.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { vec4 vertices[]; };  // xyz world
// Read too: the slot's last answers, for warm start (solver_warm_start.glsl).
layout(std430, set = 0, binding = 1) buffer Results { SolverResult results[]; };
layout(push_constant) uniform Push { SolverParams params; };

// The kinds as specialization constants, one pipeline each: llvmpipe runs both
// sides of a branch under a lane mask, so a branch on a push constant would
// cost every vertex both solvers and every reflector evaluation.
layout(constant_id = 0) const uint kSolverKind = SPEC_SOLVER_ROBUST;
layout(constant_id = 1) const uint kReflectorKind = SPEC_REFLECTOR_CUBE_MAP;
layout(constant_id = 2) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;

void main() {
  uint i = params.counts.y + gl_GlobalInvocationID.x;
  if (i >= params.counts.x) return;
  SolverParams p = params;
  p.kinds.xyz = uvec3(kSolverKind, kReflectorKind, kMirrorSide);
  results[i] = solveVertexWarm(p, results[i], vertices[i]);  // flags 0: solveVertex
}

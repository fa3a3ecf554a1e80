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
#include "solver_warm_start.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { vec4 vertices[]; };  // xyz world
// Read too: the slot's last answers, for warm start (solver_warm_start.glsl).
layout(std430, set = 0, binding = 1) buffer Results { SolverResult results[]; };
layout(push_constant) uniform Push { SolverParams params; };

#define kDefaultReflectorKind SPEC_REFLECTOR_SPHERE
#include "solver_dispatch.glsl"

#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The edge pass (host_edges.glsl) for a closed-form reflector (sphere or
// ellipsoid, solved in world space).
#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
// Never called: this pipeline only runs analytic reflectors.
vec4 sampleReflectorCube(vec3 d) { return vec4(1.0f, 0.0f, 0.0f, 0.0f); }
#include "shared/solver.h"

// The kinds as specialization constants, one pipeline each, as the solver's.
layout(constant_id = 0) const uint kReflectorKind = SPEC_REFLECTOR_SPHERE;
layout(constant_id = 1) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;

#include "host_edges.glsl"

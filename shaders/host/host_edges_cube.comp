#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The edge pass (host_edges.glsl) for a mesh reflector, solved in its own
// space through the cube map of (r, grad r).
#include "shared/host_edges.h"

layout(set = 2, binding = SPEC_EDGE_CUBE) uniform samplerCube reflectorCube;

#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
vec4 sampleReflectorCube(vec3 d) { return textureLod(reflectorCube, d, 0.0f); }
#include "shared/solver.h"

layout(constant_id = 0) const uint kReflectorKind = SPEC_REFLECTOR_CUBE_MAP;
layout(constant_id = 1) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;

#include "host_edges.glsl"

#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
// The edge pass (host_edges.glsl) for a later patch of a split mesh
// reflector (reflection/api/patch_pass.h), as host_edges_cube.comp, but a
// refined edge's midpoint obeys the patch filter's test (an answer off the
// patch, by the patch cube with one texel of slack, is no reflection: across
// a crease the neighbour's is a wrong one), and a thin patch (a crease) can
// lie between the answers of a triangle's three vertices, all off it: such a
// triangle is probed at its edges' midpoints (patchTested, probeCrossings).
#include "shared/host_edges.h"

layout(set = 2, binding = SPEC_EDGE_CUBE) uniform samplerCube reflectorCube;
layout(set = 2, binding = SPEC_EDGE_PATCH_CUBE, r32ui) uniform readonly uimage2DArray patchCube;

#define SPEC_REFLECTOR_PARAM
#define SPEC_REFLECTOR_ARG
vec4 sampleReflectorCube(vec3 d) { return textureLod(reflectorCube, d, 0.0f); }
#include "shared/solver.h"

#include "host_patch_cube.glsl"

layout(constant_id = 0) const uint kReflectorKind = SPEC_REFLECTOR_CUBE_MAP;
layout(constant_id = 1) const uint kMirrorSide = SPEC_MIRROR_OUTSIDE;

#define SPEC_EDGE_PATCH_TEST
#include "host_edges.glsl"

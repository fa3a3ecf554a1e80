#version 460
#extension GL_GOOGLE_include_directive : require
// A mesh reflector's cube map of r(d) around O, rasterised: the host's mesh
// (object space, indices pulled from its own buffer) drawn into one cube face
// as seen from O. Clip w is the distance along the face's axis, and the depth
// 1 - near / w keeps the nearest surface, as a ray from O would.
#include "shared/host_api.h"
#include "host_cube_raster.glsl"
#include "host_geometry.glsl"

layout(std430, set = 1, binding = 0) readonly buffer Mesh { HostInstance mesh[]; };
// With writePatches: each triangle's patch (reflector_patches.h).
layout(std430, set = 1, binding = 1) readonly buffer Patches { uint patchOfTriangle[]; };

layout(location = 0) out vec3 fromOrigin;
layout(location = 1) out vec3 normal;
// 1 << its triangle's patch (the draw is non-indexed: vertex i is of triangle i / 3).
layout(location = 2) flat out uint trianglePatchBit;

void main() {
  HostInstance m = mesh[0];
  uint vertex = hostIndex(m, uint(gl_VertexIndex));
  vec3 q = hostPosition(m, vertex) - push.origin;
  fromOrigin = q;
  normal = hostNormal(m, vertex);
  trianglePatchBit = push.writePatches != 0u ? 1u << patchOfTriangle[uint(gl_VertexIndex) / 3u] : 0u;
  float forward = dot(kFaceForward[push.face], q);
  gl_Position = vec4(dot(kFaceRight[push.face], q), dot(kFaceDown[push.face], q), forward - push.nearPlane, forward);
}

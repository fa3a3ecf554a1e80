#version 460
#extension GL_GOOGLE_include_directive : require
// A mesh reflector's cube map of r(d) and grad r(d) around O, built on the GPU
// from the host's own buffers (object space): one invocation per texel casts a
// ray from O through the texel centre against the triangles binned (on the
// CPU, by angular cones from O) to its tile of the cube (16 x 16 tiles per
// face), keeps the nearest hit, and stores
// (r, grad r) with grad r = -r (n - (n.d) d) / (n.d), n the interpolated vertex
// normal (the facet's where it is unusable), as the CPU builder of
// reflection/solver/reflector_mesh_cube_map.cpp does. Layers +X,-X,+Y,-Y,+Z,-Z,
// texel directions as cubeFaceDirection there. A texel whose ray misses
// (O not enclosed) stores r = 0; the CPU check at creation refuses such meshes.
// With writePatches (a shape split into patches, reflector_patches.h) the
// patch cube gets 1 << the hit triangle's patch per texel.
#include "shared/host_api.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(push_constant) uniform Push {
  vec3 origin;
  uint faceSize;
  uint triangleCount;
  uint writePatches;
} push;

#include "host_geometry.glsl"

layout(std430, set = 1, binding = 0) readonly buffer Mesh { HostInstance mesh[]; };
layout(set = 1, binding = 1, rgba32f) uniform writeonly image2DArray cube;
// [0, 6 * 256]: each tile's first entry in the list after them; then triangle numbers.
layout(std430, set = 1, binding = 2) readonly buffer Tiles { uint tiles[]; };
#define TILES_PER_SIDE 16u
layout(std430, set = 1, binding = 3) readonly buffer Patches { uint patchOfTriangle[]; };
layout(set = 1, binding = 4, r32ui) uniform writeonly uimage2DArray patchCube;

vec3 faceDirection(uint face, float s, float t) {
  float sc = 2.0 * s - 1.0;
  float tc = 2.0 * t - 1.0;
  if (face == 0u) return vec3(1.0, -tc, -sc);
  if (face == 1u) return vec3(-1.0, -tc, sc);
  if (face == 2u) return vec3(sc, 1.0, tc);
  if (face == 3u) return vec3(sc, -1.0, -tc);
  if (face == 4u) return vec3(sc, -tc, 1.0);
  return vec3(-sc, -tc, -1.0);
}

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= push.faceSize || id.y >= push.faceSize) return;
  vec3 d = normalize(faceDirection(id.z, (float(id.x) + 0.5) / float(push.faceSize),
                                   (float(id.y) + 0.5) / float(push.faceSize)));
  HostInstance m = mesh[0];
  float best = 3.4e38;
  uint hitTriangle = 0xFFFFFFFFu;
  vec2 hitUv = vec2(0.0);
  uint tile = id.z * TILES_PER_SIDE * TILES_PER_SIDE +
              (id.y * TILES_PER_SIDE / push.faceSize) * TILES_PER_SIDE +
              id.x * TILES_PER_SIDE / push.faceSize;
  uint listStart = 6u * TILES_PER_SIDE * TILES_PER_SIDE + 1u;
  for (uint k = tiles[tile]; k < tiles[tile + 1u]; ++k) {
    uint tri = tiles[listStart + k];
    vec3 a = hostPosition(m, hostIndex(m, 3u * tri));
    vec3 b = hostPosition(m, hostIndex(m, 3u * tri + 1u));
    vec3 c = hostPosition(m, hostIndex(m, 3u * tri + 2u));
    // Moller-Trumbore.
    vec3 e1 = b - a;
    vec3 e2 = c - a;
    vec3 p = cross(d, e2);
    float det = dot(e1, p);
    if (abs(det) < 1e-20) continue;
    float inv = 1.0 / det;
    vec3 s = push.origin - a;
    float u = dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    vec3 q = cross(s, e1);
    float v = dot(d, q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    float t = dot(e2, q) * inv;
    if (t > 0.0 && t < best) {
      best = t;
      hitTriangle = tri;
      hitUv = vec2(u, v);
    }
  }
  if (push.writePatches != 0u)
    imageStore(patchCube, ivec3(id), uvec4(hitTriangle == 0xFFFFFFFFu ? 0u : 1u << patchOfTriangle[hitTriangle]));
  if (hitTriangle == 0xFFFFFFFFu) {
    imageStore(cube, ivec3(id), vec4(0.0));
    return;
  }
  uint i0 = hostIndex(m, 3u * hitTriangle);
  uint i1 = hostIndex(m, 3u * hitTriangle + 1u);
  uint i2 = hostIndex(m, 3u * hitTriangle + 2u);
  vec3 n = (1.0 - hitUv.x - hitUv.y) * hostNormal(m, i0) + hitUv.x * hostNormal(m, i1) +
           hitUv.y * hostNormal(m, i2);
  if (!(dot(n, d) > 1e-3 * length(n))) {
    vec3 g = cross(hostPosition(m, i1) - hostPosition(m, i0), hostPosition(m, i2) - hostPosition(m, i0));
    n = dot(g, d) > 0.0 ? g : -g;
  }
  n = normalize(n);
  float nd = max(dot(n, d), 1e-4);
  vec3 gradient = -best * (n - dot(n, d) * d) / nd;
  imageStore(cube, ivec3(id), vec4(best, gradient));
}

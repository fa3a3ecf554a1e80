#ifndef SPECULAR_SHARED_HOST_API_H
#define SPECULAR_SHARED_HOST_API_H
// Layouts and binding numbers of the host-API passes (reflection/api) and
// their shaders (shaders/host/). Host geometry is read straight from the
// host's buffers as 32-bit words: every offset and stride here is in words.
// std430, no implicit padding.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

// Per drawn object of a frame: the host's instances first, then one entry per
// reflector (its own mesh, transform and material).
struct HostInstance {
  mat4 objectToWorld;
  mat4 normalToWorld;   // inverse transpose of objectToWorld's 3x3, in a mat4
  vec4 baseColor;       // rgb linear
  vec4 emissive;        // rgb
  float metallic;
  float roughness;
  uint resultBase;      // first SolverResult of this instance (world-vertex numbering)
  uint firstVertex;     // index value of the mesh's first vertex
  uint positionOffset;  // words, in the mesh set's position buffer
  uint positionStride;
  uint normalOffset;
  uint normalStride;
  uint uvOffset;
  uint uvStride;
  uint hasUv;           // 0: no uv stream (uv 0)
  uint indexOffset;     // words, in the mesh set's index buffer
  uint index16;         // 1: UINT16 indices, two per word, low half first
  uint triangleCount;
  uint compactedFirst;  // first index of its range in a compacted index buffer
  uint edgeFirst;       // first HostEdgeVertex of its range (shared/host_edges.h)
  uint edgeCapacity;    // HostEdgeVertex slots in that range (a multiple of 3)
  uint unused0;
  uint unused1;
  uint unused2;
};

// Push constant of the draws (112 bytes).
struct HostDrawPush {
  mat4 viewProjection;
  vec3 eye;              // E, world
  uint instance;         // HostInstance drawn (the reflector's entry for its own draws)
  float depthScale;      // reflected depth = L / (L + depthScale), L = |PV|
  uint lightCount;
  uint maskId;           // ID mask: the reflector's pixel value
  uint unused0;
  float projection22;    // projection[2][2] and [3][2]: linear view depth from
  float projection32;    // NDC depth z is projection32 / (z + projection22)
  float maskTolerance;   // relative linear-depth tolerance of the depth mask
  uint unused1;
};

// Push constant of the distant instances' environment-map draw
// (host_distant_env.*, 112 bytes).
struct HostDistantPush {
  mat4 viewProjection;
  vec3 eye;              // E, world
  uint instance;         // the reflector's HostInstance
  vec4 sphere;           // the mirror sphere, world: centre, radius
  vec4 unused0;
};

// Push constant of the per-instance compute passes (112 bytes).
struct HostComputePush {
  mat4 objectToLocal;   // instance object space -> the reflector's own space (results to
                        // world: the reflector's localToWorld; compaction: world -> pixels,
                        // x / w and y / w in framebuffer pixels, w > 0 in front of the eye)
  uint instance;        // HostInstance
  uint vertexCount;     // of the instance's mesh
  uint command;         // compaction: which indirect command (= instance)
  uint trackMotion;     // transform: 1 when the slot's positions are last frame's (warm start)
  float lengthScale;    // results to world: |PV| scale (the reflector's scale)
  uint resultCount;     // results to world: how many
  uint cullTriangles;   // compaction: 1 drops a triangle that covers no pixel centre of screenRect
  uint unused2;
  vec4 screenRect;      // compaction: the reflector's pixels lie in x0 <= x < x1, y0 <= y < y1
};

SPEC_SHARED_END

#define SPEC_HOST_LOCAL_SIZE 64

// Set 0 of every host-API pipeline that reads geometry: one mesh's buffers.
#define SPEC_HOST_MESH_POSITIONS 0  // float[] (words)
#define SPEC_HOST_MESH_NORMALS 1    // float[]
#define SPEC_HOST_MESH_UVS 2        // float[] (the position buffer when there are no uvs)
#define SPEC_HOST_MESH_INDICES 3    // uint[]

// Set 1 of the compute passes: one reflector in one frame slot.
#define SPEC_HOST_COMPUTE_RESULTS 0    // SolverResult[]
#define SPEC_HOST_COMPUTE_COMPACTED 1  // uint[] surviving triangles' indices
#define SPEC_HOST_COMPUTE_COMMANDS 2   // VkDrawIndexedIndirectCommand[] per instance
#define SPEC_HOST_COMPUTE_LOCAL 3      // vec4[] positions in the reflector's space
#define SPEC_HOST_COMPUTE_INSTANCES 4  // HostInstance[]

// Set 1 of the draws: one reflector in one frame slot.
#define SPEC_HOST_DRAW_INSTANCES 0       // HostInstance[]
#define SPEC_HOST_DRAW_RESULTS 1         // SolverResult[] (world space)
#define SPEC_HOST_DRAW_LIGHTS 2          // LightData[]
#define SPEC_HOST_DRAW_SHADOWS 3         // LightShadow[]
#define SPEC_HOST_DRAW_SHADOW_MATRICES 4 // mat4[]
#define SPEC_HOST_DRAW_SHADOW_MAP 5      // sampler2DArrayShadow
#define SPEC_HOST_DRAW_BACK_DEPTH 6      // sampler2D
#define SPEC_HOST_DRAW_MASK 7            // sampler2D (host depth) or usampler2D (host ids)
#define SPEC_HOST_DRAW_REFLECTION 8      // sampler2D reflected radiance
// Set 2 of the draws: the base colour image of the instance drawn.
#define SPEC_HOST_DRAW_BASE_COLOR 0

#endif

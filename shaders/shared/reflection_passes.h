#ifndef SPECULAR_SHARED_REFLECTION_PASSES_H
#define SPECULAR_SHARED_REFLECTION_PASSES_H
// Layouts and binding numbers shared by the environment-map baseline (samples/host)
// and its shaders (one constant also by reflection/api). std430, no implicit padding.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

// One instance whose reflection is drawn: where its triangles are, where its
// solver results are, and where its surviving triangles go.
struct ReflectedInstance {
  uint instance;        // scene instance index
  uint resultBase;      // first SolverResult of this instance (world-vertex layout)
  uint firstIndex;      // of its mesh in the scene index buffer
  uint triangleCount;   // of its mesh
  uint compactedFirst;  // first index of its range in the compacted index buffer
  uint firstVertex;     // of its mesh in the scene vertex streams
  uint unused0;
  uint unused1;
};

// Push constant of the exact method's passes (96 bytes). The first 80 bytes
// match EnvMapPush, so reflector_surface.vert serves both.
struct ReflectionPush {
  mat4 viewProjection;
  vec3 eye;           // E, world
  uint reflector;     // scene instance index of the reflector
  float depthRange;   // the reflected scene's depth is |PV| / depthRange
  uint slot;          // compaction: which ReflectedInstance
  uint lightCount;
  uint unused;
};

// Push constant of the environment-map pass (128 bytes).
struct EnvMapPush {
  mat4 viewProjection;
  vec3 eye;
  uint reflector;
  vec3 boxMin;        // parallax box, world
  uint flags;         // SPEC_ENVMAP_FLAG_*
  vec3 boxMax;
  float unused0;
  vec3 probeCenter;   // where the cube map was captured
  float unused1;
};

SPEC_SHARED_END

#define SPEC_ENVMAP_FLAG_PARALLAX 1u  // box-projected lookup

// Depth texture test slack in NDC depth: the interpolated chord of a convex
// reflector lies on or just behind its front surface, never near its back.
#define SPEC_BACKFACE_DEPTH_SLACK 1.0e-5f

// Compaction (compute), set 0.
#define SPEC_COMPACT_BINDING_INDICES 0     // uint[] scene indices
#define SPEC_COMPACT_BINDING_RESULTS 1     // SolverResult[] of this reflector
#define SPEC_COMPACT_BINDING_REFLECTED 2   // ReflectedInstance[]
#define SPEC_COMPACT_BINDING_COMPACTED 3   // uint[] compacted indices (written)
#define SPEC_COMPACT_BINDING_COMMANDS 4    // VkDrawIndexedIndirectCommand[] (indexCount atomics)
#define SPEC_COMPACT_LOCAL_SIZE 64

// Reflected scene and reflector draws, set 0.
#define SPEC_REFLECT_BINDING_POSITIONS 0      // vec4[] object space
#define SPEC_REFLECT_BINDING_ATTRIBUTES 1     // VertexAttributes[]
#define SPEC_REFLECT_BINDING_INSTANCES 2      // InstanceData[]
#define SPEC_REFLECT_BINDING_MATERIALS 3      // MaterialData[]
#define SPEC_REFLECT_BINDING_LIGHTS 4         // LightData[]
#define SPEC_REFLECT_BINDING_SHADOWS 5        // LightShadow[]
#define SPEC_REFLECT_BINDING_SHADOW_MATRICES 6  // mat4[]
#define SPEC_REFLECT_BINDING_SHADOW_MAP 7     // sampler2DArrayShadow
#define SPEC_REFLECT_BINDING_RESULTS 8        // SolverResult[] of this reflector
#define SPEC_REFLECT_BINDING_REFLECTED 9      // ReflectedInstance[]
#define SPEC_REFLECT_BINDING_BACK_DEPTH 10    // sampler2D: the reflector's back-face depth
#define SPEC_REFLECT_BINDING_INSTANCE_IDS 11  // usampler2D: the frame's instance ids
#define SPEC_REFLECT_BINDING_REFLECTION 12    // sampler2D: reflected radiance (composite)
#define SPEC_REFLECT_BINDING_CUBE 13          // samplerCube: envmap
// Set 1: the base colour texture of the material drawn.
#define SPEC_REFLECT_BINDING_BASE_COLOR 0

#endif

#ifndef SPECULAR_SHARED_RENDER_TYPES_H
#define SPECULAR_SHARED_RENDER_TYPES_H
// Struct layouts and binding numbers shared by engine/render (C++) and its
// shaders (GLSL). Every struct is std430 and identical in C++: members are
// ordered so no implicit padding exists, and engine/render static_asserts the
// sizes and offsets.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

// One vertex's shading attributes (positions live in their own vec4 stream, so
// a compute shader can read world positions from a tightly strided buffer).
struct VertexAttributes {
  vec4 normal;  // xyz object-space normal, w = 0
  vec2 uv;
  vec2 unused;
};

// Per instance: where it is and what it is made of.
struct InstanceData {
  mat4 objectToWorld;
  mat4 normalToWorld;  // inverse transpose of objectToWorld's upper 3x3 (in a mat4)
  uint material;       // index into the material array
  uint mesh;           // index of the mesh in the scene
  uint firstVertex;    // of the mesh in the shared vertex streams
  uint vertexCount;
};

// glTF metallic-roughness factors; the base colour texture is bound per draw.
struct MaterialData {
  vec4 baseColorFactor;
  vec4 emissive;  // rgb emitted radiance, w unused
  float metallic;
  float roughness;
  int baseColorTexture;  // index into the scene's textures, -1: none (white bound)
  uint unused;
};

// Which layers of the shadow-map array hold a light's depth: 1 layer for a
// directional or narrow spot light, 6 (cube faces +X,-X,+Y,-Y,+Z,-Z around the
// light) for a point light or a wide spot light; count 0: unshadowed.
struct LightShadow {
  uint firstLayer;
  uint layerCount;
  uint filterRadius;  // PCF: 2r x 2r bilinear taps one texel apart (0: one tap)
  uint perspective;   // 1: perspective layers (point, spot), 0: orthographic
  // World size of one shadow texel: absolute for orthographic layers, per unit
  // distance from the light for perspective ones.
  float texelSize;
  float normalOffsetTexels;  // receiver offset along its normal, in texels
  float unused0;
  float unused1;
};

// Per frame, as the forward pass's push constant (96 bytes), so recording a
// frame writes no buffer: the camera and the number of lights.
struct FrameData {
  mat4 viewProjection;
  vec4 eye;  // xyz world eye position, w = 1
  uint lightCount;
  uint shadowLayerCount;
  uint unused0;
  uint unused1;
};

SPEC_SHARED_END

// Descriptor set 0 of the forward pass (the scene and its shadow maps).
#define SPEC_FORWARD_BINDING_INSTANCES 0        // buffer InstanceData[]
#define SPEC_FORWARD_BINDING_MATERIALS 1        // buffer MaterialData[]
#define SPEC_FORWARD_BINDING_LIGHTS 2           // buffer LightData[]
#define SPEC_FORWARD_BINDING_SHADOWS 3          // buffer LightShadow[] (one per light)
#define SPEC_FORWARD_BINDING_SHADOW_MATRICES 4  // buffer mat4[] (one per shadow layer)
#define SPEC_FORWARD_BINDING_SHADOW_MAP 5       // sampler2DArrayShadow, every layer
// Descriptor set 1 of the forward pass (per material texture).
#define SPEC_FORWARD_BINDING_BASE_COLOR 0   // sampler2D, sRGB, bilinear, repeat

// Descriptor set 0 of the shadow pass.
#define SPEC_SHADOW_BINDING_INSTANCES 0     // buffer InstanceData[]

#endif

// The host's per-frame uniforms (std140), shared by its two shaders; the C++
// twin is HostFrameUniforms in host_forward.h.
struct HostLight {
  vec4 positionKind;    // xyz world position, w: 0 point, 1 directional
  vec4 directionRange;  // xyz unit direction the light travels, w: range (0 infinite)
  vec4 colorIntensity;  // rgb linear colour, w: intensity (cd or lux)
  mat4 shadowMatrix;    // world -> the light's shadow layer (Vulkan clip)
  vec4 shadow;          // x: layer, y: world size of a texel, z: 1 shadowed, 0 not
};

layout(std140, set = 0, binding = 0) uniform HostFrame {
  mat4 viewProjection;
  vec4 eye;
  uvec4 lightCount;  // x
  HostLight lights[4];
};

layout(push_constant) uniform HostDraw {
  mat4 model;
  vec4 baseColor;
  vec4 metallicRoughness;  // x metallic, y perceptual roughness
};

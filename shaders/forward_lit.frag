#version 460
#extension GL_GOOGLE_include_directive : require
// Lit forward pass, fragment stage: emissive + direct light from every light
// through shared/shading.h (the same BRDF and light model as the Embree
// reference), each times its filtered shadow-map visibility. No ambient.
// Writes linear radiance (alpha 1) and the instance index + 1.
#include "shared/render_types.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) flat in uint inInstance;

layout(push_constant) uniform Frame { FrameData frame; };
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_MATERIALS) readonly buffer Materials {
  MaterialData materials[];
};
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_LIGHTS) readonly buffer Lights {
  LightData lights[];
};
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_SHADOWS) readonly buffer Shadows {
  LightShadow shadows[];
};
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_SHADOW_MATRICES) readonly buffer
    ShadowMatrices {
  mat4 shadowMatrices[];
};
layout(set = 0, binding = SPEC_FORWARD_BINDING_SHADOW_MAP) uniform sampler2DArrayShadow shadowMap;
layout(set = 1, binding = SPEC_FORWARD_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;

layout(location = 0) out vec4 outRadiance;
layout(location = 1) out uint outInstanceId;

#include "shadow_lookup.glsl"

void main() {
  InstanceData instance = instances[inInstance];
  MaterialData material = materials[instance.material];
  vec3 baseColor = material.baseColorFactor.rgb * texture(baseColorTexture, inUv).rgb;

  // Two-sided shading: a back face seen (only open meshes are drawn without
  // culling) is shaded with its normal turned towards the viewer, as the
  // reference does.
  vec3 n = normalize(inWorldNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(frame.eye.xyz - inWorldPosition);

  vec3 radiance = material.emissive.rgb;
  for (uint i = 0u; i < frame.lightCount; ++i) {
    vec3 l = lightDirection(lights[i], inWorldPosition);
    vec3 direct = lightIrradiance(lights[i], inWorldPosition) *
                  brdfCosine(n, l, v, baseColor, material.metallic, material.roughness);
    if (any(greaterThan(direct, vec3(0.0)))) direct *= shadowVisibility(i, inWorldPosition, n);
    radiance += direct;
  }
  outRadiance = vec4(radiance, 1.0);
  outInstanceId = inInstance + 1u;
}

// A host surface point lit as the reflected scene lights it: the instance's
// BRDF (shared/shading.h) with each host light, times the host's shadow-map
// visibility (shadow_lookup.glsl), plus emissive, sent in one direction. For
// host_reflected.frag (towards the mirror) and host_distant_capture.frag
// (towards the reflector's O). Declares the draw set's instance, light and
// shadow bindings and the base colour texture; GLSL only, include after
// shared/host_api.h, shared/render_types.h, shared/shading.h and the push
// constant (push.lightCount).
#ifndef SPECULAR_HOST_SHADE_GLSL
#define SPECULAR_HOST_SHADE_GLSL

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(std430, set = 1, binding = SPEC_HOST_DRAW_LIGHTS) readonly buffer Lights {
  LightData lights[];
};
layout(std430, set = 1, binding = SPEC_HOST_DRAW_SHADOWS) readonly buffer Shadows {
  LightShadow shadows[];
};
layout(std430, set = 1, binding = SPEC_HOST_DRAW_SHADOW_MATRICES) readonly buffer ShadowMatrices {
  mat4 shadowMatrices[];
};
layout(set = 1, binding = SPEC_HOST_DRAW_SHADOW_MAP) uniform sampler2DArrayShadow shadowMap;
layout(set = 2, binding = SPEC_HOST_DRAW_BASE_COLOR) uniform sampler2D baseColorTexture;

#include "shadow_lookup.glsl"

// What point `position` (normal n, turned towards `outgoing`) of instance
// `instanceIndex` sends along the unit direction `outgoing`.
vec3 shadeHostPoint(uint instanceIndex, vec3 position, vec3 n, vec2 uv, vec3 outgoing) {
  HostInstance instance = instances[instanceIndex];
  vec3 baseColor = instance.baseColor.rgb * texture(baseColorTexture, uv).rgb;
  vec3 radiance = instance.emissive.rgb;
  for (uint i = 0u; i < push.lightCount; ++i) {
    vec3 direct = shadeLight(lights[i], position, n, outgoing, baseColor, instance.metallic,
                             instance.roughness);
    if (any(greaterThan(direct, vec3(0.0)))) direct *= shadowVisibility(i, position, n);
    radiance += direct;
  }
  return radiance;
}

#endif

#version 460
#extension GL_GOOGLE_include_directive : require
// The reflected scene, fragment stage: discards fragments behind the
// reflector's frontmost back faces, then shades V with direction-dependent
// lighting (paper 3.3.5): its BRDF with each host light as the incoming and
// V -> P as the outgoing direction, times the host's shadow-map visibility,
// plus emissive. The mirror's reflectance is applied by the composite.
#include "shared/host_api.h"
#include "shared/reflection_passes.h"
#include "shared/render_types.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inVertex;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec3 inReflection;
layout(location = 4) flat in uint inInstance;

layout(push_constant) uniform Push { HostDrawPush push; };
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
layout(set = 1, binding = SPEC_HOST_DRAW_BACK_DEPTH) uniform sampler2D backDepth;
layout(set = 2, binding = SPEC_HOST_DRAW_BASE_COLOR) uniform sampler2D baseColorTexture;

layout(location = 0) out vec4 outRadiance;

#include "shadow_lookup.glsl"

void main() {
  vec4 clipP = push.viewProjection * vec4(inReflection, 1.0);
  float depthP = clipP.z / clipP.w;
  if (depthP > texelFetch(backDepth, ivec2(gl_FragCoord.xy), 0).r + SPEC_BACKFACE_DEPTH_SLACK)
    discard;

  HostInstance instance = instances[inInstance];
  vec3 baseColor = instance.baseColor.rgb * texture(baseColorTexture, inUv).rgb;
  // V touching the mirror is its own reflection (|PV| = 0, the solver's
  // touching case): V -> P then has no direction float can resolve, and
  // normalize(0) is NaN or, on some drivers, huge (a triangle with its
  // vertices on a mirror sphere reached 2e7 on lavapipe). V is then seen where
  // it is, so it is shaded towards the eye.
  vec3 toMirror = inReflection - inVertex;
  float gap = length(toMirror);
  vec3 towardsMirror = gap > 1.0e-6 * length(push.eye - inVertex) ? toMirror / gap
                                                                   : normalize(push.eye - inVertex);
  // Two-sided, as the reference: the normal turned towards the ray it sends.
  vec3 n = normalize(inNormal);
  if (dot(n, towardsMirror) < 0.0) n = -n;

  vec3 radiance = instance.emissive.rgb;
  for (uint i = 0u; i < push.lightCount; ++i) {
    vec3 direct = shadeLight(lights[i], inVertex, n, towardsMirror, baseColor, instance.metallic,
                             instance.roughness);
    if (any(greaterThan(direct, vec3(0.0)))) direct *= shadowVisibility(i, inVertex, n);
    radiance += direct;
  }
  outRadiance = vec4(radiance, 1.0);
}

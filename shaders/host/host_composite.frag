#version 460
#extension GL_GOOGLE_include_directive : require
// Adds the reflection to the host's colour target on the reflector's pixels
// (shading.h's formula): mirrorReflectance(base, metallic, dot(n, v)) times
// the reflected radiance at this pixel. Additive blending (alpha untouched:
// the source alpha is 0); the stencil keeps the mask, a depth test the
// reflector's frontmost surface.
#include "shared/host_api.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(push_constant) uniform Push { HostDrawPush push; };
layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(set = 1, binding = SPEC_HOST_DRAW_REFLECTION) uniform sampler2D reflection;
layout(set = 2, binding = SPEC_HOST_DRAW_BASE_COLOR) uniform sampler2D baseColorTexture;

layout(location = 0) out vec4 outRadiance;

void main() {
  HostInstance instance = instances[push.instance];
  vec3 baseColor = instance.baseColor.rgb * texture(baseColorTexture, inUv).rgb;
  vec3 v = normalize(push.eye - inWorld);
  vec3 n = normalize(inNormal);
  if (dot(n, v) < 0.0) n = -n;
  vec3 reflected = texelFetch(reflection, ivec2(gl_FragCoord.xy), 0).rgb;
  outRadiance = vec4(mirrorReflectance(baseColor, instance.metallic, dot(n, v)) * reflected, 0.0);
}

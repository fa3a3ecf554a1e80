#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 5: adds the reflection to the reflector's own shading (shading.h's
// formula): mirrorReflectance(base, metallic, dot(n, v)) times the reflected
// radiance of pass 4 at this pixel. Additive blending; the stencil keeps the
// reflector's visible pixels and a depth test its frontmost surface.
#include "shared/reflection_passes.h"
#include "shared/render_types.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(push_constant) uniform Push { ReflectionPush push; };
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_MATERIALS) readonly buffer Materials {
  MaterialData materials[];
};
layout(set = 0, binding = SPEC_REFLECT_BINDING_REFLECTION) uniform sampler2D reflection;
layout(set = 1, binding = SPEC_REFLECT_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;

layout(location = 0) out vec4 outRadiance;

void main() {
  MaterialData material = materials[instances[push.reflector].material];
  vec3 baseColor = material.baseColorFactor.rgb * texture(baseColorTexture, inUv).rgb;
  vec3 v = normalize(push.eye - inWorld);
  vec3 n = normalize(inNormal);
  if (dot(n, v) < 0.0) n = -n;
  vec3 reflected = texelFetch(reflection, ivec2(gl_FragCoord.xy), 0).rgb;
  outRadiance = vec4(mirrorReflectance(baseColor, material.metallic, dot(n, v)) * reflected, 0.0);
}

#version 460
#extension GL_GOOGLE_include_directive : require
// The environment-map baseline: on the reflector's visible pixels (instance id
// = reflector + 1), adds mirrorReflectance(base, metallic, dot(n, v)) times the
// cube map read along the reflected direction, or (parallax flag) towards where
// the reflected ray leaves the box, seen from the cube's centre.
#include "shared/reflection_passes.h"
#include "shared/render_types.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(push_constant) uniform Push { EnvMapPush push; };
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_MATERIALS) readonly buffer Materials {
  MaterialData materials[];
};
layout(set = 0, binding = SPEC_REFLECT_BINDING_INSTANCE_IDS) uniform usampler2D instanceIds;
layout(set = 0, binding = SPEC_REFLECT_BINDING_CUBE) uniform samplerCube environment;
layout(set = 1, binding = SPEC_REFLECT_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;

layout(location = 0) out vec4 outRadiance;

// Where the ray x + t r (t > 0) leaves the box [lo, hi] (x inside).
vec3 boxExit(vec3 x, vec3 r, vec3 lo, vec3 hi) {
  vec3 safe = mix(vec3(1.0e-20), vec3(-1.0e-20), lessThan(r, vec3(0.0)));
  vec3 rr = mix(r, safe, lessThan(abs(r), vec3(1.0e-20)));
  vec3 far = max((lo - x) / rr, (hi - x) / rr);
  float t = max(min(min(far.x, far.y), far.z), 0.0);
  return x + t * r;
}

void main() {
  if (texelFetch(instanceIds, ivec2(gl_FragCoord.xy), 0).r != push.reflector + 1u) discard;
  MaterialData material = materials[instances[push.reflector].material];
  vec3 baseColor = material.baseColorFactor.rgb * texture(baseColorTexture, inUv).rgb;
  vec3 v = normalize(push.eye - inWorld);
  vec3 n = normalize(inNormal);
  if (dot(n, v) < 0.0) n = -n;
  vec3 r = reflect(-v, n);
  vec3 lookup = r;
  if ((push.flags & SPEC_ENVMAP_FLAG_PARALLAX) != 0u)
    lookup = boxExit(inWorld, r, push.boxMin, push.boxMax) - push.probeCenter;
  vec3 environmentRadiance = textureLod(environment, lookup, 0.0).rgb;
  outRadiance =
      vec4(mirrorReflectance(baseColor, material.metallic, dot(n, v)) * environmentRadiance, 0.0);
}

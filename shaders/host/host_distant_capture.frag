#version 460
#extension GL_GOOGLE_include_directive : require
// One face of a reflector's environment map of its distant instances
// (reflection/api/distant_envmap.h): a host instance drawn from the
// reflector's O (push.eye) by host_reflector.vert, lit as the reflected scene
// lights it (host_shade.glsl) and sent towards O, two-sided as the reference.
#include "shared/host_api.h"
#include "shared/render_types.h"
#include "shared/shading.h"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(push_constant) uniform Push { HostDrawPush push; };

layout(location = 0) out vec4 outRadiance;

#include "host_shade.glsl"

void main() {
  vec3 towardsO = normalize(push.eye - inWorld);
  vec3 n = normalize(inNormal);
  if (dot(n, towardsO) < 0.0) n = -n;
  outRadiance = vec4(shadeHostPoint(push.instance, inWorld, n, inUv, towardsO), 1.0);
}

#version 460
#extension GL_GOOGLE_include_directive : require
// The distant instances' environment map (reflection/api/distant_envmap.h)
// on the reflector's pixels that no exact reflection covered: on the mirror
// sphere's front point along the eye ray through the fragment (its own mesh
// drawn at depth 1 by host_distant_env.vert, front faces only), the eye ray
// reflected about the sphere's normal looks the cube up. A face of the other
// side would find the same front point.
#include "shared/host_api.h"

layout(location = 0) in vec3 inWorld;

layout(push_constant) uniform Push { HostDistantPush push; };
layout(set = 3, binding = 0) uniform samplerCube distant;

layout(location = 0) out vec4 outRadiance;

void main() {
  vec3 view = normalize(inWorld - push.eye);
  vec3 toEye = push.eye - push.sphere.xyz;
  float b = dot(view, toEye);
  float c = dot(toEye, toEye) - push.sphere.w * push.sphere.w;
  // A mesh pixel just beyond the sphere's outline takes its outline point.
  float t = -b - sqrt(max(b * b - c, 0.0));
  vec3 n = normalize(push.eye + t * view - push.sphere.xyz);
  outRadiance = vec4(texture(distant, reflect(view, n)).rgb, 1.0);
}

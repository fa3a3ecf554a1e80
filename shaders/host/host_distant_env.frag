#version 460
#extension GL_GOOGLE_include_directive : require
// The distant instances' environment map (reflection/api/distant_envmap.h)
// on the reflector's pixels that no exact reflection covered: on the mirror
// sphere's front point along the eye ray through the fragment (its own mesh
// drawn by host_reflector.vert, push.instance its entry), the eye ray
// reflected about the sphere's normal looks the cube up. Written at depth 1,
// the cleared depth, with a less-or-equal test, so an exact reflection drawn
// before keeps its pixel; a back face finds the same front point.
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
  gl_FragDepth = 1.0;
  outRadiance = vec4(texture(distant, reflect(view, n)).rgb, 1.0);
}

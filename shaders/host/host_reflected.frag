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
layout(set = 1, binding = SPEC_HOST_DRAW_BACK_DEPTH) uniform sampler2D backDepth;

layout(location = 0) out vec4 outRadiance;

#include "host_shade.glsl"

void main() {
  vec4 clipP = push.viewProjection * vec4(inReflection, 1.0);
  float depthP = clipP.z / clipP.w;
  if (depthP > texelFetch(backDepth, ivec2(gl_FragCoord.xy), 0).r + SPEC_BACKFACE_DEPTH_SLACK)
    discard;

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

  outRadiance = vec4(shadeHostPoint(inInstance, inVertex, n, inUv, towardsMirror), 1.0);
}

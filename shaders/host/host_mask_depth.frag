#version 460
#extension GL_GOOGLE_include_directive : require
// Mask from the host's depth (the reflector redrawn): a reflector fragment is
// visible when its linear view depth is not beyond the host's depth at the
// pixel by more than the relative tolerance, i.e. nothing the host drew is in
// front of it; the stencil op writes 1 there. Linear depths, so the tolerance
// means the same near and far.
#include "shared/host_api.h"

layout(push_constant) uniform Push { HostDrawPush push; };
layout(set = 1, binding = SPEC_HOST_DRAW_MASK) uniform sampler2D hostDepth;

float linearDepth(float z) { return push.projection32 / (z + push.projection22); }

void main() {
  float host = linearDepth(texelFetch(hostDepth, ivec2(gl_FragCoord.xy), 0).r);
  if (linearDepth(gl_FragCoord.z) > host * (1.0 + push.maskTolerance)) discard;
}

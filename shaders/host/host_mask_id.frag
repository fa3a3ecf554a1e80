#version 460
#extension GL_GOOGLE_include_directive : require
// Mask from the host's id image (drawn over a full-screen triangle): keeps
// the pixels whose id is the reflector's maskId; the stencil op writes 1.
#include "shared/host_api.h"

layout(push_constant) uniform Push { HostDrawPush push; };
layout(set = 1, binding = SPEC_HOST_DRAW_MASK) uniform usampler2D hostIds;

void main() {
  if (texelFetch(hostIds, ivec2(gl_FragCoord.xy), 0).r != push.maskId) discard;
}

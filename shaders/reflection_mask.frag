#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 3: keeps the pixels where the opaque pass's visible surface is the
// reflector (instance id = reflector + 1); the pipeline's stencil op writes 1
// there. Writes no colour.
#include "shared/reflection_passes.h"

layout(push_constant) uniform Push { ReflectionPush push; };
layout(set = 0, binding = SPEC_REFLECT_BINDING_INSTANCE_IDS) uniform usampler2D instanceIds;

void main() {
  if (texelFetch(instanceIds, ivec2(gl_FragCoord.xy), 0).r != push.reflector + 1u) discard;
}

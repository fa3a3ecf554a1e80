#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 1 of the paper's 3.3.6: the reflector's frontmost back-facing polygons
// into a depth texture (the pipeline culls front faces; no fragment shader).
// Vertex pulling: gl_VertexIndex is the global vertex number from the scene's
// index buffer.
#include "shared/reflection_passes.h"
#include "shared/render_types.h"

layout(push_constant) uniform Push { ReflectionPush push; };
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_POSITIONS) readonly buffer Positions {
  vec4 positions[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};

void main() {
  vec4 world = instances[push.reflector].objectToWorld * vec4(positions[gl_VertexIndex].xyz, 1.0);
  gl_Position = push.viewProjection * world;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// The host's forward pass: its own vertex layout (normal, then position).
#include "host_frame.glsl"

layout(location = 0) in vec3 inNormal;
layout(location = 1) in vec3 inPosition;
layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;

void main() {
  vec4 world = model * vec4(inPosition, 1.0);
  outWorld = world.xyz;
  outNormal = transpose(inverse(mat3(model))) * inNormal;
  gl_Position = viewProjection * world;
}

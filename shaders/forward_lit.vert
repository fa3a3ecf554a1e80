#version 460
#extension GL_GOOGLE_include_directive : require
// Lit forward pass, vertex stage: world-space position, normal and uv for the
// fragment stage; instances arrive through firstInstance = instance index.
#include "shared/render_types.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(push_constant) uniform Frame { FrameData frame; };
layout(std430, set = 0, binding = SPEC_FORWARD_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};

layout(location = 0) out vec3 outWorldPosition;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) flat out uint outInstance;

void main() {
  InstanceData instance = instances[gl_InstanceIndex];
  vec4 world = instance.objectToWorld * vec4(inPosition, 1.0);
  outWorldPosition = world.xyz;
  outWorldNormal = mat3(instance.normalToWorld) * inNormal;
  outUv = inUv;
  outInstance = uint(gl_InstanceIndex);
  gl_Position = frame.viewProjection * world;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// The reflector redrawn for shading its reflection (exact composite and the
// environment map): world position, normal and uv. Vertex pulling, the
// reflector's instance in the push constant (the first 80 bytes of
// ReflectionPush and EnvMapPush, which agree).
#include "shared/reflection_passes.h"
#include "shared/render_types.h"

layout(push_constant) uniform Push {
  mat4 viewProjection;
  vec3 eye;
  uint reflector;
} push;
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_POSITIONS) readonly buffer Positions {
  vec4 positions[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_ATTRIBUTES) readonly buffer Attributes {
  VertexAttributes attributes[];
};
layout(std430, set = 0, binding = SPEC_REFLECT_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;

void main() {
  InstanceData instance = instances[push.reflector];
  uint vertex = uint(gl_VertexIndex);
  vec4 world = instance.objectToWorld * vec4(positions[vertex].xyz, 1.0);
  outWorld = world.xyz;
  outNormal = mat3(instance.normalToWorld) * attributes[vertex].normal.xyz;
  outUv = attributes[vertex].uv;
  gl_Position = push.viewProjection * world;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// Shadow-map depth pass: positions only, one layer of the shadow-map array per
// draw (its view-projection in the push constant). No fragment shader: depth
// is all it writes. Instances arrive through firstInstance = instance index.
#include "shared/render_types.h"

layout(location = 0) in vec3 inPosition;

layout(std430, set = 0, binding = SPEC_SHADOW_BINDING_INSTANCES) readonly buffer Instances {
  InstanceData instances[];
};

layout(push_constant) uniform ShadowPush { mat4 lightViewProjection; } push;

void main() {
  vec4 world = instances[gl_InstanceIndex].objectToWorld * vec4(inPosition, 1.0);
  gl_Position = push.lightViewProjection * world;
}

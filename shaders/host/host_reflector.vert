#version 460
#extension GL_GOOGLE_include_directive : require
// The reflector's own mesh (push.instance), drawn non-indexed: vertex i of
// the draw is index i of the host's index list (pulled from its buffer, so
// the host's index buffer needs no INDEX_BUFFER usage). For the back-face
// depth, the depth mask and the composite.
#include "shared/host_api.h"

layout(push_constant) uniform Push { HostDrawPush push; };

#include "host_geometry.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
// The composite draws the reflector twice, its depth first and then the
// reflection at that depth: no fused multiply-adds that one pipeline's
// compilation could choose and the other's not. (`invariant gl_Position`
// would say more, but Mesa 22's SPIR-V reader, lavapipe's, ignores that
// decoration on the gl_PerVertex member with a warning.)
precise gl_Position;

void main() {
  HostInstance instance = instances[push.instance];
  uint vertex = hostIndex(instance, uint(gl_VertexIndex));
  vec4 world = instance.objectToWorld * vec4(hostPosition(instance, vertex), 1.0);
  outWorld = world.xyz;
  outNormal = mat3(instance.normalToWorld) * hostNormal(instance, vertex);
  outUv = hostUv(instance, vertex);
  gl_Position = push.viewProjection * world;
}

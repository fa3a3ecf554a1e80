#version 460
#extension GL_GOOGLE_include_directive : require
// The reflector's own mesh (push.instance) for the distant instances'
// environment map (host_distant_env.frag): drawn non-indexed as
// host_reflector.vert draws it, at depth 1, the reflected scene's cleared
// depth, so that a less-or-equal test leaves the map only where no exact
// reflection was drawn (and is done before the fragment shader runs).
#include "shared/host_api.h"

layout(push_constant) uniform Push { HostDistantPush push; };

#include "host_geometry.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};

layout(location = 0) out vec3 outWorld;

void main() {
  HostInstance instance = instances[push.instance];
  uint vertex = hostIndex(instance, uint(gl_VertexIndex));
  vec4 world = instance.objectToWorld * vec4(hostPosition(instance, vertex), 1.0);
  outWorld = world.xyz;
  vec4 clip = push.viewProjection * world;
  gl_Position = vec4(clip.xy, clip.w, clip.w);
}

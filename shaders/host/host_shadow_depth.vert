#version 460
#extension GL_GOOGLE_include_directive : require
// The module's own shadow maps (SpecularContextDesc::ownShadowMapSize): one
// host mesh (push.instance) drawn non-indexed into one shadow layer
// (push.viewProjection: world -> that layer's clip space), its indices
// pulled from the host's buffer as host_reflector.vert does. Depth only.
#include "shared/host_api.h"

layout(push_constant) uniform Push { HostDrawPush push; };

#include "host_geometry.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};

void main() {
  HostInstance instance = instances[push.instance];
  uint vertex = hostIndex(instance, uint(gl_VertexIndex));
  gl_Position = push.viewProjection * (instance.objectToWorld * vec4(hostPosition(instance, vertex), 1.0));
}

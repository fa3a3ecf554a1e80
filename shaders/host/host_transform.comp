#version 460
#extension GL_GOOGLE_include_directive : require
// The solver's input for one instance and one reflector: each vertex of the
// instance's mesh, read from the host's buffer, moved into the reflector's own
// space (objectToLocal = inverse(reflectorToWorld) * objectToWorld), where the
// reflector's shape and cube map are described. The solver then runs
// unchanged on these positions; host_results_to_world.comp maps its answers
// back. Recomputed every frame, so instances and reflectors move for free.
// w: with push.trackMotion, how far the vertex moved since the slot's last
// frame wrote it (warm start's test, solver_warm_start.glsl); else -1, unknown.
#include "shared/host_api.h"

layout(local_size_x = SPEC_HOST_LOCAL_SIZE) in;
layout(push_constant) uniform Push { HostComputePush push; };

#include "host_geometry.glsl"

layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_LOCAL) buffer Local { vec4 local[]; };
layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.vertexCount) return;
  HostInstance instance = instances[push.instance];
  vec3 p = hostPosition(instance, instance.firstVertex + i);
  uint index = instance.resultBase + i;
  vec3 moved = (push.objectToLocal * vec4(p, 1.0)).xyz;
  local[index] = vec4(moved, push.trackMotion != 0u ? distance(moved, local[index].xyz) : -1.0);
}

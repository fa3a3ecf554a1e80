#version 460
#extension GL_GOOGLE_include_directive : require
// The reflected scene: vertex V of an instance (gl_InstanceIndex is its
// HostInstance, gl_VertexIndex its index value) drawn where its reflection P
// projects (host_reflected.glsl). Only triangles whose three vertices
// converged get here.
#include "shared/host_api.h"
#include "shared/solver_types.h"

layout(push_constant) uniform Push { HostDrawPush push; };

#include "host_geometry.glsl"
#include "host_reflected.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(std430, set = 1, binding = SPEC_HOST_DRAW_RESULTS) readonly buffer Results {
  SolverResult results[];
};

void main() {
  HostInstance instance = instances[gl_InstanceIndex];
  uint vertex = uint(gl_VertexIndex);
  SolverResult result = results[instance.resultBase + (vertex - instance.firstVertex)];
  emitReflected(uint(gl_InstanceIndex),
                (instance.objectToWorld * vec4(hostPosition(instance, vertex), 1.0)).xyz,
                mat3(instance.normalToWorld) * hostNormal(instance, vertex),
                hostUv(instance, vertex), result.pointLength);
}

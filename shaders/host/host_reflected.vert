#version 460
#extension GL_GOOGLE_include_directive : require
// The reflected scene: vertex V of an instance (gl_InstanceIndex is its
// HostInstance, gl_VertexIndex its index value) drawn where its reflection P
// projects, with depth L / (L + depthScale), L = |PV|: monotonic in L, so the
// depth test keeps the reflected surface nearest to the mirror, with no scene
// bounds needed. Only triangles whose three vertices converged get here.
#include "shared/host_api.h"
#include "shared/solver_types.h"

layout(push_constant) uniform Push { HostDrawPush push; };

#include "host_geometry.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(std430, set = 1, binding = SPEC_HOST_DRAW_RESULTS) readonly buffer Results {
  SolverResult results[];
};

layout(location = 0) out vec3 outVertex;      // V, world
layout(location = 1) out vec3 outNormal;      // at V, world
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec3 outReflection;  // P, world
layout(location = 4) flat out uint outInstance;

void main() {
  HostInstance instance = instances[gl_InstanceIndex];
  uint vertex = uint(gl_VertexIndex);
  SolverResult result = results[instance.resultBase + (vertex - instance.firstVertex)];
  outVertex = (instance.objectToWorld * vec4(hostPosition(instance, vertex), 1.0)).xyz;
  outNormal = mat3(instance.normalToWorld) * hostNormal(instance, vertex);
  outUv = hostUv(instance, vertex);
  outReflection = result.pointLength.xyz;
  outInstance = uint(gl_InstanceIndex);
  vec4 clip = push.viewProjection * vec4(result.pointLength.xyz, 1.0);
  float length = max(result.pointLength.w, 0.0);
  clip.z = (length / (length + push.depthScale)) * clip.w;
  gl_Position = clip;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// The reflected scene's extra triangles from the edge pass (host_edges.glsl):
// each vertex a point of a source triangle of the instance (gl_InstanceIndex),
// its position, normal and uv interpolated from the triangle's vertices, drawn
// where its solved reflection projects (host_reflected.glsl). A slot beyond
// the instance's range (the pass ran out of slots) is drawn as nothing.
#include "shared/host_api.h"
#include "shared/host_edges.h"

layout(push_constant) uniform Push { HostDrawPush push; };

#include "host_geometry.glsl"
#include "host_reflected.glsl"

layout(std430, set = 1, binding = SPEC_HOST_DRAW_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(std430, set = 3, binding = SPEC_EDGE_DRAW_VERTICES) readonly buffer EdgeVertices {
  HostEdgeVertex edgeVertices[];
};

void main() {
  HostInstance instance = instances[gl_InstanceIndex];
  uint slot = uint(gl_VertexIndex) - instance.edgeFirst;
  if (slot >= instance.edgeCapacity) {
    gl_Position = vec4(0.0, 0.0, 2.0, 1.0);  // beyond the far plane: clipped
    return;
  }
  HostEdgeVertex v = edgeVertices[uint(gl_VertexIndex)];
  vec3 w = vec3(1.0 - v.barycentric.x - v.barycentric.y, v.barycentric);
  vec3 position = vec3(0.0), normal = vec3(0.0);
  vec2 uv = vec2(0.0);
  for (uint k = 0u; k < 3u; ++k) {
    uint vertex = hostIndex(instance, 3u * v.triangle + k);
    position += w[k] * hostPosition(instance, vertex);
    normal += w[k] * hostNormal(instance, vertex);
    uv += w[k] * hostUv(instance, vertex);
  }
  emitReflected(uint(gl_InstanceIndex), (instance.objectToWorld * vec4(position, 1.0)).xyz,
                mat3(instance.normalToWorld) * normal, uv, v.pointLength);
}

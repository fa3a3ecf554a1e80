// What both steps of the edge pass (shared/host_edges.h) read and write, and
// the tests they share. GLSL only; include after shared/host_api.h,
// shared/host_edges.h and shared/solver_types.h.
#ifndef SPECULAR_HOST_EDGES_COMMON_GLSL
#define SPECULAR_HOST_EDGES_COMMON_GLSL

struct DrawIndexedCommand {  // VkDrawIndexedIndirectCommand
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};

layout(std430, set = 1, binding = SPEC_EDGE_RESULTS) readonly buffer Results {
  SolverResult results[];
};
layout(std430, set = 1, binding = SPEC_EDGE_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};
layout(std430, set = 1, binding = SPEC_EDGE_COMPACTED) writeonly buffer Compacted {
  uint compacted[];
};
layout(std430, set = 1, binding = SPEC_EDGE_COMMANDS) buffer Commands {
  DrawIndexedCommand commands[];
};
layout(std430, set = 1, binding = SPEC_EDGE_PARAMS) readonly buffer Params { HostEdgeParams edge; };
layout(std430, set = 1, binding = SPEC_EDGE_DISPATCH) buffer Dispatches { uvec4 dispatches[]; };
// SpecularEdgeStats: triangles listed, refined and clipped, extra triangles.
layout(std430, set = 1, binding = SPEC_EDGE_STATS) buffer Stats { uvec4 stats; };

bool reflects(uint status) { return status == SPEC_SOLVER_CONVERGED; }
// Statuses past which the reflection ends (the mirror's contour or its clip
// plane, or V inside it): an edge into one of them is cut, not dropped.
bool ends(uint status) { return status == SPEC_SOLVER_NO_REFLECTION || status == SPEC_SOLVER_INSIDE; }

// The pixel where P projects, or a huge value behind the eye.
vec2 pixel(vec3 point) {
  vec4 clip = edge.viewProjection * vec4(point, 1.0);
  if (!(clip.w > 0.0)) return vec2(3.0e38);
  return (clip.xy / clip.w * 0.5 + 0.5) * edge.extent;
}

// Whether a reflected edge between pixels a and b is long enough to test.
bool testedChord(vec2 a, vec2 b) {
  return distance(a, b) >= edge.minChordPixels && a.x < 1.0e30 && b.x < 1.0e30;
}

#endif

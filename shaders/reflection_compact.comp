#version 460
#extension GL_GOOGLE_include_directive : require
// Triangle compaction for the reflected scene: one invocation per triangle of
// one reflected instance (push.slot). A triangle whose three vertices have a
// converged reflection is appended to the instance's range of the compacted
// index buffer; the instance's indirect draw counts its indices. Triangles with
// a vertex without a valid reflection are left out, so they are never drawn.
// The order of the surviving triangles is not preserved (atomics); the depth
// test, not the order, decides what is seen.
#include "shared/reflection_passes.h"
#include "shared/solver_types.h"

layout(local_size_x = SPEC_COMPACT_LOCAL_SIZE) in;

layout(push_constant) uniform Push { ReflectionPush push; };

struct DrawCommand {  // VkDrawIndexedIndirectCommand
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};

layout(std430, set = 0, binding = SPEC_COMPACT_BINDING_INDICES) readonly buffer Indices {
  uint indices[];
};
layout(std430, set = 0, binding = SPEC_COMPACT_BINDING_RESULTS) readonly buffer Results {
  SolverResult results[];
};
layout(std430, set = 0, binding = SPEC_COMPACT_BINDING_REFLECTED) readonly buffer Reflected {
  ReflectedInstance reflected[];
};
layout(std430, set = 0, binding = SPEC_COMPACT_BINDING_COMPACTED) writeonly buffer Compacted {
  uint compacted[];
};
layout(std430, set = 0, binding = SPEC_COMPACT_BINDING_COMMANDS) buffer Commands {
  DrawCommand commands[];
};

void main() {
  ReflectedInstance target = reflected[push.slot];
  uint triangle = gl_GlobalInvocationID.x;
  if (triangle >= target.triangleCount) return;
  uint first = target.firstIndex + 3u * triangle;
  uint v0 = indices[first];
  uint v1 = indices[first + 1u];
  uint v2 = indices[first + 2u];
  uint base = target.resultBase - target.firstVertex;  // world vertex of a global vertex
  if (results[base + v0].status != SPEC_SOLVER_CONVERGED ||
      results[base + v1].status != SPEC_SOLVER_CONVERGED ||
      results[base + v2].status != SPEC_SOLVER_CONVERGED)
    return;
  uint slot = atomicAdd(commands[push.slot].indexCount, 3u);
  uint out0 = target.compactedFirst + slot;
  compacted[out0] = v0;
  compacted[out0 + 1u] = v1;
  compacted[out0 + 2u] = v2;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// Triangle compaction for one instance and one reflector: a triangle whose
// three vertices converged is appended to the instance's range of the
// compacted index buffer (as the mesh's own index values) and counted in its
// indirect draw. Order is not preserved; the depth test decides what is seen.
// With push.cullTriangles, one that can put no fragment on the reflector's
// pixels is dropped (host_reflected_cull.glsl).
#include "shared/host_api.h"
#include "shared/solver_types.h"
#include "host_reflected_cull.glsl"

layout(local_size_x = SPEC_HOST_LOCAL_SIZE) in;
layout(push_constant) uniform Push { HostComputePush push; };

#include "host_geometry.glsl"

struct DrawCommand {  // VkDrawIndexedIndirectCommand
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};

layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_RESULTS) readonly buffer Results {
  SolverResult results[];
};
layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_COMPACTED) writeonly buffer Compacted {
  uint compacted[];
};
layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_COMMANDS) buffer Commands {
  DrawCommand commands[];
};
layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_INSTANCES) readonly buffer Instances {
  HostInstance instances[];
};

void main() {
  HostInstance instance = instances[push.instance];
  uint triangle = gl_GlobalInvocationID.x;
  if (triangle >= instance.triangleCount) return;
  uint v0 = hostIndex(instance, 3u * triangle);
  uint v1 = hostIndex(instance, 3u * triangle + 1u);
  uint v2 = hostIndex(instance, 3u * triangle + 2u);
  uint base = instance.resultBase - instance.firstVertex;  // world vertex of an index value
  if (results[base + v0].status != SPEC_SOLVER_CONVERGED ||
      results[base + v1].status != SPEC_SOLVER_CONVERGED ||
      results[base + v2].status != SPEC_SOLVER_CONVERGED)
    return;
  if (push.cullTriangles != 0u &&
      !reflectedTriangleCovers(reflectedPixel(push.objectToLocal, results[base + v0].pointLength.xyz),
                               reflectedPixel(push.objectToLocal, results[base + v1].pointLength.xyz),
                               reflectedPixel(push.objectToLocal, results[base + v2].pointLength.xyz),
                               push.screenRect))
    return;
  uint slot = atomicAdd(commands[push.command].indexCount, 3u);
  uint out0 = instance.compactedFirst + slot;
  compacted[out0] = v0;
  compacted[out0 + 1u] = v1;
  compacted[out0 + 2u] = v2;
}

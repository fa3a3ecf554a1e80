#version 460
#extension GL_GOOGLE_include_directive : require
// The solver answered in the reflector's own space: P back to world space and
// |PV| scaled by the reflector's (uniform) scale, so every later pass and the
// host's copy see world-space results.
#include "shared/host_api.h"
#include "shared/solver_types.h"

layout(local_size_x = SPEC_HOST_LOCAL_SIZE) in;
layout(push_constant) uniform Push { HostComputePush push; };
layout(std430, set = 1, binding = SPEC_HOST_COMPUTE_RESULTS) buffer Results {
  SolverResult results[];
};

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.resultCount) return;
  vec4 pl = results[i].pointLength;
  results[i].pointLength = vec4((push.objectToLocal * vec4(pl.xyz, 1.0)).xyz, pl.w * push.lengthScale);
}

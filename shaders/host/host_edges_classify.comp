#version 460
#extension GL_GOOGLE_include_directive : require
// The edge pass's first step (shared/host_edges.h), one invocation per
// triangle of one instance: a triangle whose three vertices reflect and whose
// reflected edges are all too short to be tested goes to the compacted index
// list (as host_compact.comp does); one whose reflection ends inside it, or
// with a longer edge, is listed for host_edges_*.comp; the rest is dropped
// (no vertex reflects, or one was not solved, or, with edge.cullTriangles, it
// would be drawn as it is but covers no pixel centre of the reflector's
// rectangle: host_reflected_cull.glsl).
#include "shared/host_api.h"
#include "shared/host_edges.h"
#include "shared/solver_types.h"

layout(local_size_x = SPEC_HOST_LOCAL_SIZE) in;
layout(push_constant) uniform Push { HostComputePush push; };

#include "host_geometry.glsl"
#include "host_edges_common.glsl"
#include "host_reflected_cull.glsl"

layout(std430, set = 1, binding = SPEC_EDGE_WORK) writeonly buffer Work { uint work[]; };

void main() {
  HostInstance instance = instances[push.instance];
  uint triangle = gl_GlobalInvocationID.x;
  if (triangle >= instance.triangleCount) return;
  uint v[3];
  vec2 at[3];
  uint good = 0u, ended = 0u;
  uint base = instance.resultBase - instance.firstVertex;  // world vertex of an index value
  for (uint k = 0u; k < 3u; ++k) {
    v[k] = hostIndex(instance, 3u * triangle + k);
    SolverResult r = results[base + v[k]];
    good += reflects(r.status) ? 1u : 0u;
    ended += ends(r.status) ? 1u : 0u;
    at[k] = pixel(r.pointLength.xyz);
  }
  // A thin patch can lie between the answers of a triangle's vertices,
  // which all reflect off it: the pass probes its edges where they reflect
  // over the patch's rectangle (NaN or behind the eye: not over it).
  bool crossing = edge.patchBit != 0u && good == 0u && ended == 3u && at[0].x < 1.0e30 &&
                  at[1].x < 1.0e30 && at[2].x < 1.0e30 &&
                  reflectedTriangleCovers(at[0], at[1], at[2], edge.screenRect);
  if (!crossing && (good == 0u || good + ended < 3u)) return;
  bool listed = good < 3u;
  for (uint k = 0u; k < 3u && !listed && edge.refineLevels > 0u; ++k)
    listed = testedChord(at[k], at[(k + 1u) % 3u]);
  if (!listed) {
    if (edge.cullTriangles != 0u && !reflectedTriangleCovers(at[0], at[1], at[2], edge.screenRect)) return;
    uint slot = atomicAdd(commands[push.command].indexCount, 3u);
    for (uint k = 0u; k < 3u; ++k) compacted[instance.compactedFirst + slot + k] = v[k];
    return;
  }
  atomicAdd(stats.x, 1u);
  uint n = atomicAdd(dispatches[push.command].w, 1u);
  if (n % SPEC_HOST_LOCAL_SIZE == 0u) atomicAdd(dispatches[push.command].x, 1u);
  work[instance.compactedFirst / 3u + n] = triangle;
}

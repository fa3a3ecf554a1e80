#ifndef SPECULAR_SHARED_HOST_EDGES_H
#define SPECULAR_SHARED_HOST_EDGES_H
// Layouts of the edge pass (shaders/host/host_edges.glsl, reflection/api/
// edge_pass.*): the reflected triangles that the vertices alone draw wrongly,
// those straddling the end of the reflection (clipped there) and those whose
// edges' reflections leave their straight chords (subdivided), written as
// extra vertices drawn after the compacted triangles. std430, no implicit padding.
#include "shared/compat.h"
#include "shared/solver_types.h"

SPEC_SHARED_BEGIN

// The edge pass runs in two steps: host_edges_classify.comp sends each
// triangle that the vertices draw right to the compacted list and lists the
// others (straddling the end of the reflection, or with an edge long enough
// to be tested), and host_edges_*.comp works through that list alone, so its
// invocations do alike work (llvmpipe runs 8 in step).

// What the edge pass needs of one reflector in one frame (384 bytes).
struct HostEdgeParams {
  SolverParams solver;   // as the vertex solve (in the reflector's space)
  mat4 localToWorld;     // that space -> world (identity for an analytic reflector)
  mat4 worldToLocal;
  mat4 viewProjection;
  vec2 extent;           // the target in pixels
  float lengthScale;     // |PV| scale from the solve's space to world
  float refinePixels;    // an edge whose midpoint leaves its chord by more is split
  uint refineLevels;     // halvings of an original edge at most; 0: clip only
  uint bisections;       // steps of the search for the end of the reflection on an edge
  float minChordPixels;  // a reflected edge shorter than this is not tested
  uint cullTriangles;    // 1: a triangle drawn as it is that covers no pixel centre of
                         // screenRect is dropped (host_reflected_cull.glsl)
  vec4 screenRect;       // the reflector's pixels lie in x0 <= x < x1, y0 <= y < y1
  uint patchBit;         // a later patch of a split reflector (host_edges_patch.comp): 1 << the
                         // patch; its triangles with every vertex reflecting off the patch,
                         // over its rectangle, are probed at their edges' midpoints; else 0
  float cutReach;        // a cut where the solves ran out of iterations is carried on this many
                         // last bisection intervals past the last probe that reflects
                         // (host_edges.glsl's boundary); 0: not carried
  uint unused1;
  uint unused2;
};

// One vertex of an extra reflected triangle (32 bytes): a point of the source
// triangle, by its barycentric coordinates, with its reflection solved.
struct HostEdgeVertex {
  vec4 pointLength;   // xyz: P (world); w: |PV|
  vec2 barycentric;   // weights of the triangle's second and third vertex
  uint triangle;      // the source triangle in the instance's index list
  uint unused0;
};

SPEC_SHARED_END

// Set 1 of the edge pass: one reflector in one frame slot.
#define SPEC_EDGE_RESULTS 0      // SolverResult[] (world space)
#define SPEC_EDGE_LOCAL 1        // vec4[] positions in the solve's space
#define SPEC_EDGE_INSTANCES 2    // HostInstance[]
#define SPEC_EDGE_COMPACTED 3    // uint[] surviving triangles' indices
#define SPEC_EDGE_COMMANDS 4     // VkDrawIndexedIndirectCommand[] per instance
#define SPEC_EDGE_VERTICES 5     // HostEdgeVertex[]
#define SPEC_EDGE_DRAWS 6        // VkDrawIndirectCommand[] per instance
#define SPEC_EDGE_PARAMS 7       // HostEdgeParams
#define SPEC_EDGE_WORK 8         // uint[]: per instance, its triangles for the edge pass
#define SPEC_EDGE_DISPATCH 9     // uvec4[] per instance: VkDispatchIndirectCommand, then the count
#define SPEC_EDGE_STATS 10       // uvec4: SpecularEdgeStats of the frame (all instances)
// Set 2 of the edge pass (mesh reflectors only): the reflector's cube map,
// and for a later patch the patch cube (r32ui 2D array: 1 << the patch at each texel).
#define SPEC_EDGE_CUBE 0
#define SPEC_EDGE_PATCH_CUBE 1
// Set 3 of the extra draw: the extra vertices.
#define SPEC_EDGE_DRAW_VERTICES 0

// Extra vertex slots per instance: three per source triangle plus this many
// (a coarse object can need several pieces for each of its few triangles).
#define SPEC_EDGE_SLACK_VERTICES 768u

#endif

// The edge pass's second step, one invocation per triangle that the first
// (host_edges_classify.comp) listed, of one instance, for one reflector.
// Beyond the paper (section 4.5), which draws a triangle only when its three
// vertices reflect and then with straight edges:
// - a triangle whose reflection ends inside it (some vertices without one:
//   beyond the reflector's contour seen from the eye or its clip plane, or
//   inside the mirror) is cut where it ends: on each edge from a vertex that
//   reflects to one that does not, the end is found by bisection with the
//   solver on the edge, and the part that reflects is drawn;
// - an edge whose true reflection leaves the straight chord between its
//   reflected ends by more than refinePixels at its midpoint is split there,
//   recursively to refineLevels halvings.
// Whether an edge is split or where it is cut depends on the edge alone (its
// end points, computed the same way from both triangles beside it), so
// neighbouring triangles agree and no crack opens between them. What needs
// neither goes to the compacted index list; the rest is written as extra
// vertices (shared/host_edges.h), drawn by host_reflected_edges.vert.
// The includer defines kReflectorKind, kMirrorSide, sampleReflectorCube and
// includes shared/solver.h first; for a split reflector's later patch also
// SPEC_EDGE_PATCH_TEST and host_patch_cube.glsl.
#include "shared/host_api.h"
#include "shared/host_edges.h"

layout(local_size_x = SPEC_HOST_LOCAL_SIZE) in;
layout(push_constant) uniform Push { HostComputePush push; };

#include "host_geometry.glsl"

#include "host_edges_common.glsl"

struct DrawCommand {  // VkDrawIndirectCommand
  uint vertexCount;
  uint instanceCount;
  uint firstVertex;
  uint firstInstance;
};

layout(std430, set = 1, binding = SPEC_EDGE_LOCAL) readonly buffer Local { vec4 local[]; };
layout(std430, set = 1, binding = SPEC_EDGE_VERTICES) writeonly buffer EdgeVertices {
  HostEdgeVertex edgeVertices[];
};
layout(std430, set = 1, binding = SPEC_EDGE_DRAWS) buffer EdgeDraws { DrawCommand edgeDraws[]; };
layout(std430, set = 1, binding = SPEC_EDGE_WORK) readonly buffer Work { uint work[]; };

// A point of the source triangle with its reflection.
struct Corner {
  vec3 x;           // in the solve's space
  vec3 barycentric;
  vec4 pointLength; // world P, |PV|
  uint status;
};

// A triangle on the work stack. depth[k] belongs to the edge from corner k to
// k + 1: its halvings from an edge of the mesh; kKnown marks an edge already
// tested and left whole (its test would give the same answer again).
struct Piece {
  Corner c[3];
  uint depth[3];
};

const uint kKnown = 0x100u;
const uint kStack = 8u;
const uint kMaxPieces = 96u;  // pieces handled per source triangle, a bound on the work
const uint kMaxIterations = 8u;  // per solve of the pass

// The direction about O of a corner's reflection, in the solve's space.
vec3 reflectionDirection(Corner c) {
  vec3 local = (edge.worldToLocal * vec4(c.pointLength.xyz, 1.0)).xyz;
  return safeNormalize(local - vec3(edge.solver.origin));
}

// The point x of the source triangle solved warm from `start` (a direction
// about O near its reflection: the solver's own start can fall on another
// reflection of a non-convex mirror), classified as solveVertex does
// (shared/solver.h) but for the concave middle zone. The only solve of the
// pass: each call site inlines the whole solver.
Corner solvedFrom(vec3 x, vec3 barycentric, vec3 start) {
  SolverParams p = edge.solver;
  p.kinds.xyz = uvec3(SPEC_SOLVER_ROBUST, kReflectorKind, kMirrorSide);
  // Warm, a solve converges in a few steps (Newton); one that needs more
  // probes beyond the contour, where it would spend every step to fail.
  p.kinds.w = min(p.kinds.w, kMaxIterations);
  vec3 origin = vec3(p.origin);
  p.eye = vec4(vec3(p.eye) - origin, p.eye.w);
  p.origin = vec4(vec3(0.0), p.origin.w);
  p.shape = vec4(vec3(p.shape) - origin, p.shape.w);
  vec3 vertex = x - origin;
  float vertexDistance = length(vertex);
  vec3 towardsVertex = vertexDistance > 0.0 ? vertex / vertexDistance : start;
  if (dot(start, start) == 0.0) start = towardsVertex;
  SurfaceSample atVertex = evaluateSurface(p, towardsVertex);
  float height = abs(vertexDistance - atVertex.radius);
  float eyeDistance = length(vec3(p.eye));
  float eyeHeight = abs(eyeDistance - evaluateSurface(p, vec3(p.eye) / eyeDistance).radius);
  SolveState state = solveRobust(p, vertex, start, max(min(height, eyeHeight) / atVertex.radius, 1.0e-6));
  PathSample s = state.best;
  float slack = p.origin.w * length(vec3(p.eye) - s.point) / (p.eye.w * s.radius);
  Corner c;
  c.x = x;
  c.barycentric = barycentric;
  c.status = state.converged && isFinite3(s.point) ? SPEC_SOLVER_CONVERGED : SPEC_SOLVER_MAX_ITERATIONS;
  if (s.facing < -slack || clipExcess(p, s.point) > slack * s.radius) c.status = SPEC_SOLVER_NO_REFLECTION;
  if (height <= SPEC_SOLVER_TOUCHING * atVertex.radius) {
    s.point = atVertex.radius * towardsVertex;  // V touches the mirror: its own reflection
    c.status = SPEC_SOLVER_CONVERGED;
  } else if (!onReflectingSide(p, vertexDistance, atVertex.radius)) {
    c.status = SPEC_SOLVER_INSIDE;
  }
  c.pointLength = vec4((edge.localToWorld * vec4(s.point + origin, 1.0)).xyz,
                       length(vertex - s.point) * edge.lengthScale);
  return c;
}

// A later patch's probe whose answer lies off the patch (by the patch cube,
// one texel of slack, as the patch filter's) is no reflection: it is
// another patch's. Only the midpoints of refine and probeCrossings are
// tested: across a crease a refined midpoint on the neighbour's reflection
// bent the edge onto it (the teapot's foot showed bands a few pixels low),
// while a bisection probe there is nearly right across a border where the
// normals are continuous and fills pixels up to the neighbour's cut (with
// the bisections tested too, mean FLIP over the built-in teapot 0.0568,
// without 0.0551).
Corner patchTested(Corner c) {
#ifdef SPEC_EDGE_PATCH_TEST
  if (reflects(c.status) && (patchesNear(reflectionDirection(c), 1) & edge.patchBit) == 0u)
    c.status = SPEC_SOLVER_NO_REFLECTION;
#endif
  return c;
}

// Whether the edge a -> b (both reflecting) is split at its midpoint `m`:
// its reflection leaves the chord there by more than refinePixels, or ends
// between a and b (then the halves are cut).
bool splitEdge(Corner a, Corner b, uint depth, out Corner m) {
  m = a;
  if ((depth & kKnown) != 0u || depth >= edge.refineLevels) return false;
  vec2 pa = pixel(a.pointLength.xyz);
  vec2 pb = pixel(b.pointLength.xyz);
  if (!testedChord(pa, pb)) return false;
  // a.x + b.x is b.x + a.x in float: both triangles beside the edge get the same point.
  m = patchTested(solvedFrom(0.5 * (a.x + b.x), 0.5 * (a.barycentric + b.barycentric),
                             safeNormalize(reflectionDirection(a) + reflectionDirection(b))));
  // On a mesh reflector (star-shaped, not convex: a teapot's neck) a
  // midpoint without a reflection between two with one is a fold, where the
  // reflection goes on at another point, not its end: keep the chord there.
  if (ends(m.status)) return kReflectorKind != SPEC_REFLECTOR_CUBE_MAP;
  if (!reflects(m.status)) return false;  // not solved there: keep the chord
  // A miss beyond a quarter of the chord is a jump to another reflection (a
  // fold), which halving would only stretch: keep the chord.
  float miss = distance(pixel(m.pointLength.xyz), 0.5 * (pa + pb));
  return miss > edge.refinePixels && miss < 0.25 * distance(pa, pb);
}

// Where the reflection ends on the edge from `inside` (reflects) to `outside`
// (does not): the last point found to reflect, each probe solved warm from
// the last that reflected (the same steps from both triangles beside the edge).
// Where the last probe that failed ran out of iterations and edge.cutReach
// > 0 (a later patch of a split reflector), the cut is carried on past it,
// cutReach times the last bisection interval further along the edge (at
// most to `outside`), its reflection extrapolated along the line through
// the last two probes that reflected: a later patch's solves can stop
// converging well before its reflection ends, and the cuts left gaps of
// unreflected pixels (on the built-in teapot, jagged black lines across the
// lid's dome, most of them away from its border: carried on only within 4
// texels of another patch in the patch cube, the gain was lost); carried
// past, the pieces cover them, and what lands off the patch is trimmed by
// the patch's mask.
Corner boundary(Corner inside, Corner outside) {
  Corner best = inside, before = inside;
  float lo = 0.0, hi = 1.0, beforeT = 0.0;
  uint failed = outside.status;
  [[dont_unroll]] for (uint i = 0u; i < edge.bisections; ++i) {
    float t = 0.5 * (lo + hi);
    Corner c = solvedFrom(inside.x + t * (outside.x - inside.x),
                          inside.barycentric + t * (outside.barycentric - inside.barycentric),
                          reflectionDirection(best));
    if (reflects(c.status)) {
      before = best;
      beforeT = lo;
      lo = t;
      best = c;
    } else {
      hi = t;
      failed = c.status;
    }
  }
  if (edge.cutReach > 0.0 && lo > beforeT && failed == SPEC_SOLVER_MAX_ITERATIONS) {
    float to = min(lo + edge.cutReach * (hi - lo), 1.0);
    best.pointLength += (to - lo) / (lo - beforeT) * (best.pointLength - before.pointLength);
    best.x = inside.x + to * (outside.x - inside.x);
    best.barycentric = inside.barycentric + to * (outside.barycentric - inside.barycentric);
  }
  return best;
}

uint gTriangle;
uint gCommand;
HostInstance gInstance;
Piece gStack[kStack];
uint gTop;
bool gWhole;    // the piece on the stack is the source triangle, its corners all reflecting
uint gIndex[3]; // the source triangle's index values
uint gEmitted;  // extra triangles written for this source triangle
bool gRefined;  // an edge of it was split

void emit(Piece t) {
  uint at = atomicAdd(edgeDraws[gCommand].vertexCount, 3u);
  if (at + 3u > gInstance.edgeCapacity) return;  // over the instance's slots: drawn as degenerate
  ++gEmitted;
  for (uint k = 0u; k < 3u; ++k) {
    HostEdgeVertex v;
    v.pointLength = t.c[k].pointLength;
    v.barycentric = t.c[k].barycentric.yz;
    v.triangle = gTriangle;
    v.unused0 = 0u;
    edgeVertices[gInstance.edgeFirst + at + k] = v;
  }
}

Piece piece(Corner a, Corner b, Corner c, uint dab, uint dbc, uint dca) {
  Piece t;
  t.c[0] = a;
  t.c[1] = b;
  t.c[2] = c;
  t.depth[0] = dab;
  t.depth[1] = dbc;
  t.depth[2] = dca;
  return t;
}

// Pushed for more work, or drawn as it is when the stack is full.
void pushPiece(Piece t) {
  if (gTop < kStack) {
    gStack[gTop] = t;
    ++gTop;
  } else {
    emit(t);
  }
}

uint halfDepth(uint depth) { return (depth & 0xFFu) + 1u; }

// A piece with every corner reflecting: split along the edges that need it.
void refine(Piece t) {
  Corner m[3];
  bool split[3];
  uint n = 0u;
  // Not unrolled, nor are the other loops around a solve: each copy would
  // inline the solver again (the compile time grows with every copy).
  [[dont_unroll]] for (uint k = 0u; k < 3u; ++k) {
    split[k] = splitEdge(t.c[k], t.c[(k + 1u) % 3u], t.depth[k], m[k]);
    n += split[k] ? 1u : 0u;
  }
  if (n == 0u && gWhole) {
    // The source triangle itself, whole and straight: the compacted list.
    uint slot = atomicAdd(commands[gCommand].indexCount, 3u);
    for (uint k = 0u; k < 3u; ++k) compacted[gInstance.compactedFirst + slot + k] = gIndex[k];
    return;
  }
  gWhole = false;
  if (n == 0u) {
    emit(t);
    return;
  }
  gRefined = true;
  uint inner = 1u;  // a new edge inside the piece: one halving deeper than the deepest split
  for (uint k = 0u; k < 3u; ++k)
    if (split[k]) inner = max(inner, halfDepth(t.depth[k]));
  // Rotate so that edge 0 is split and, with two splits, edge 1 as well.
  uint r = 0u;
  if (n == 1u) r = split[0] ? 0u : (split[1] ? 1u : 2u);
  if (n == 2u) r = !split[2] ? 0u : (!split[0] ? 1u : 2u);
  Corner c0 = t.c[r], c1 = t.c[(r + 1u) % 3u], c2 = t.c[(r + 2u) % 3u];
  Corner m0 = m[r], m1 = m[(r + 1u) % 3u], m2 = m[(r + 2u) % 3u];
  uint d0 = halfDepth(t.depth[r]), d1 = t.depth[(r + 1u) % 3u], d2 = t.depth[(r + 2u) % 3u];
  // An edge left whole was tested already (kKnown) unless the test was skipped.
  uint k1 = d1 | kKnown, k2 = d2 | kKnown;
  if (n == 1u) {
    pushPiece(piece(c0, m0, c2, d0, inner, k2));
    pushPiece(piece(m0, c1, c2, d0, k1, inner));
  } else if (n == 2u) {
    uint h1 = halfDepth(d1);
    pushPiece(piece(m0, c1, m1, d0, h1, inner));
    pushPiece(piece(c0, m0, m1, d0, inner, inner));
    pushPiece(piece(c0, m1, c2, inner, h1, k2));
  } else {
    uint h1 = halfDepth(d1), h2 = halfDepth(d2);
    pushPiece(piece(c0, m0, m2, d0, inner, h2));
    pushPiece(piece(m0, c1, m1, d0, h1, inner));
    pushPiece(piece(m2, m1, c2, inner, h1, h2));
    pushPiece(piece(m0, m1, m2, inner, inner, inner));
  }
}

// A piece whose reflection ends inside it: the part that reflects, as one
// or two pieces (the cut is a new edge inside the source triangle).
void clip(Piece t) {
  Corner polygon[4];
  uint depth[4];
  uint n = 0u;
  uint inner = 1u;
  for (uint k = 0u; k < 3u; ++k)
    if (reflects(t.c[k].status) != reflects(t.c[(k + 1u) % 3u].status))
      inner = max(inner, halfDepth(t.depth[k]));
  [[dont_unroll]] for (uint k = 0u; k < 3u; ++k) {
    Corner a = t.c[k], b = t.c[(k + 1u) % 3u];
    uint d = t.depth[k] & 0xFFu;  // a piece of the edge: its test is new
    bool fromA = reflects(a.status);
    if (fromA) {
      polygon[n] = a;
      depth[n] = reflects(b.status) ? t.depth[k] : d;
      ++n;
    }
    if (fromA != reflects(b.status)) {
      polygon[n] = boundary(fromA ? a : b, fromA ? b : a);
      depth[n] = fromA ? inner : d;  // from a: the cut to the next crossing follows
      ++n;
    }
  }
  if (n == 3u) {
    pushPiece(piece(polygon[0], polygon[1], polygon[2], depth[0], depth[1], depth[2]));
  } else if (n == 4u) {
    pushPiece(piece(polygon[0], polygon[1], polygon[2], depth[0], depth[1], inner));
    pushPiece(piece(polygon[0], polygon[2], polygon[3], inner, depth[2], depth[3]));
  }
}

#ifdef SPEC_EDGE_PATCH_TEST
// A triangle whose vertices all reflect off a thin patch (a crease), which
// can lie between their answers: each edge's midpoint solved from the mean
// of its ends' answers where that direction meets the patch within 2 texels
// (else left unsolved, no reflection: on the built-in scene at 512x512 the
// same picture, and the edge pass of every reflection at 303 against 348 ms,
// specular_passes_timing's medians on lavapipe; probing a grid of points
// inside the triangle too, or solving from the nearest direction on the
// patch within 8 texels, changed nothing measurable there);
// where one reflects on the patch, the triangle is split at the midpoints
// into four pieces, which clip cuts round them.
bool probeCrossings(Piece t) {
  Corner m[3];
  bool any = false;
  [[dont_unroll]] for (uint k = 0u; k < 3u; ++k) {
    Corner a = t.c[k], b = t.c[(k + 1u) % 3u];
    vec3 start = safeNormalize(reflectionDirection(a) + reflectionDirection(b));
    m[k] = a;
    m[k].x = 0.5 * (a.x + b.x);
    m[k].barycentric = 0.5 * (a.barycentric + b.barycentric);
    m[k].pointLength = 0.5 * (a.pointLength + b.pointLength);
    m[k].status = SPEC_SOLVER_NO_REFLECTION;
    if ((patchesNear(start, 2) & edge.patchBit) != 0u)
      m[k] = patchTested(solvedFrom(m[k].x, m[k].barycentric, start));
    any = any || reflects(m[k].status);
  }
  if (!any) return false;
  pushPiece(piece(t.c[0], m[0], m[2], 1u, 1u, 1u));
  pushPiece(piece(m[0], t.c[1], m[1], 1u, 1u, 1u));
  pushPiece(piece(m[2], m[1], t.c[2], 1u, 1u, 1u));
  pushPiece(piece(m[0], m[1], m[2], 1u, 1u, 1u));
  return true;
}
#endif

void main() {
  gInstance = instances[push.instance];
  gCommand = push.command;
  if (gl_GlobalInvocationID.x >= dispatches[gCommand].w) return;
  gTriangle = work[gInstance.compactedFirst / 3u + gl_GlobalInvocationID.x];
  Piece t;
  uint good = 0u, ended = 0u;
  uint base = gInstance.resultBase - gInstance.firstVertex;  // world vertex of an index value
  for (uint k = 0u; k < 3u; ++k) {
    uint v = hostIndex(gInstance, 3u * gTriangle + k);
    gIndex[k] = v;
    SolverResult r = results[base + v];
    t.c[k].x = local[base + v].xyz;
    t.c[k].barycentric = vec3(k == 0u ? 1.0 : 0.0, k == 1u ? 1.0 : 0.0, k == 2u ? 1.0 : 0.0);
    t.c[k].pointLength = r.pointLength;
    t.c[k].status = r.status;
    t.depth[k] = 0u;
    good += reflects(r.status) ? 1u : 0u;
    ended += ends(r.status) ? 1u : 0u;
  }
  gWhole = good == 3u;
  gTop = 0u;
  gEmitted = 0u;
  gRefined = false;
#ifdef SPEC_EDGE_PATCH_TEST
  if (good == 0u && ended == 3u) {
    if (!probeCrossings(t)) return;
  } else
#endif
  {
    if (good == 0u || good + ended < 3u) return;  // no reflection, or one not solved: dropped
    pushPiece(t);
  }
  for (uint handled = 0u; gTop > 0u; ++handled) {
    --gTop;
    Piece p = gStack[gTop];
    uint reflecting = 0u;
    for (uint k = 0u; k < 3u; ++k) reflecting += reflects(p.c[k].status) ? 1u : 0u;
    if (reflecting == 0u) continue;
    if (reflecting < 3u) {
      clip(p);
    } else if (handled < kMaxPieces) {
      refine(p);
    } else {
      emit(p);
    }
  }
  if (gRefined) atomicAdd(stats.y, 1u);
  if (good < 3u) atomicAdd(stats.z, 1u);
  atomicAdd(stats.w, gEmitted);
}

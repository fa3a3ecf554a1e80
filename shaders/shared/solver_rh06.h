#ifndef SPECULAR_SHARED_SOLVER_RH06_H
#define SPECULAR_SHARED_SOLVER_RH06_H
// The `rh06` solver: the paper's triangle secant method (section 3.3.3). Three
// samples A, B, C with their path-length gradients; the point D of their plane
// whose linearly interpolated gradient has the smallest norm replaces the
// sample with the largest gradient. An ill-conditioned system backtracks: the
// most recently discarded sample comes back in place of one that is not the
// newest, at most once per discard, so it cannot bounce forever; when there is
// nothing to bring back, the worst sample is rebuilt off the line of the other
// two. Stop rule: the triangle's longest edge, projected, is under the
// tolerance in pixels (the paper's projected area accepts long slivers).
#include "shared/solver_robust.h"

SPEC_SHARED_BEGIN

#define SPEC_RH06_MIN_EDGE 1.0e-3f  // radians: the smallest starting triangle
#define SPEC_RH06_ILL_CONDITIONED 1.0e-8f

struct Triangle {
  PathSample a;
  PathSample b;
  PathSample c;
};

SPEC_FN PathSample triangleVertex(Triangle t, uint i) { return i == 0u ? t.a : (i == 1u ? t.b : t.c); }

SPEC_FN Triangle replaceVertex(Triangle t, uint i, PathSample s) {
  if (i == 0u) t.a = s;
  else if (i == 1u) t.b = s;
  else t.c = s;
  return t;
}

// The vertex with the largest gradient, never `keep` (the newest one).
SPEC_FN uint worstVertex(Triangle t, uint keep) {
  uint worst = 3u;
  float worstNorm = -1.0f;
  for (uint i = 0u; i < 3u; ++i) {
    PathSample s = triangleVertex(t, i);
    float norm = dot(s.gradient, s.gradient);
    if (i != keep && norm > worstNorm) {
      worst = i;
      worstNorm = norm;
    }
  }
  return worst;
}

SPEC_FN uint bestVertex(Triangle t) {
  uint best = 0u;
  for (uint i = 1u; i < 3u; ++i) {
    PathSample s = triangleVertex(t, i);
    PathSample b = triangleVertex(t, best);
    if (dot(s.gradient, s.gradient) < dot(b.gradient, b.gradient)) best = i;
  }
  return best;
}

SPEC_FN float longestEdgePixels(SolverParams p, Triangle t) {
  return max(pixelDistance(p, t.a.point, t.b.point),
             max(pixelDistance(p, t.b.point, t.c.point), pixelDistance(p, t.c.point, t.a.point)));
}

// A direction off the great circle through u and v, making an equilateral triangle with them.
SPEC_FN vec3 equilateralApex(vec3 u, vec3 v) {
  vec3 middle = safeNormalize(u + v);
  if (dot(middle, middle) == 0.0f) middle = tangentBasis(u).t1;  // antipodal: any midpoint
  vec3 along = safeNormalize(v - u);
  vec3 across = safeNormalize(cross(middle, along));
  if (dot(across, across) == 0.0f) across = tangentBasis(middle).t2;
  float edge = max(length(v - u), SPEC_RH06_MIN_EDGE);
  return normalize(middle + 0.8660254f * edge * across);
}

SPEC_FN SolveState solveRh06(SolverParams p, vec3 vertex, vec3 towardsVertex, vec3 towardsEye SPEC_REFLECTOR_PARAM) {
  // Start: A = projection of V, B = projection of E, C making ABC equilateral.
  vec3 da = towardsVertex;
  vec3 db = towardsEye;
  if (length(db - da) < SPEC_RH06_MIN_EDGE) {  // degenerate: V on the ray from O towards E
    TangentBasis basis = tangentBasis(safeNormalize(da + db));
    da = normalize(da - 0.5f * SPEC_RH06_MIN_EDGE * basis.t1);
    db = normalize(db + 0.5f * SPEC_RH06_MIN_EDGE * basis.t1);
  }
  Triangle tri;
  tri.a = samplePath(p, vertex, da SPEC_REFLECTOR_ARG);
  tri.b = samplePath(p, vertex, db SPEC_REFLECTOR_ARG);
  tri.c = samplePath(p, vertex, equilateralApex(da, db) SPEC_REFLECTOR_ARG);
  uint newest = 3u;  // none yet
  PathSample discarded = tri.c;
  bool canBacktrack = false;

  SolveState state;
  state.iterations = 0u;
  state.converged = false;
  while (state.iterations < p.kinds.w) {
    if (longestEdgePixels(p, tri) < p.origin.w) {
      state.converged = true;
      break;
    }
    state.iterations += 1u;
    vec3 a = tri.a.gradient - tri.c.gradient;
    vec3 b = tri.b.gradient - tri.c.gradient;
    vec3 c = tri.c.gradient;
    float aa = dot(a, a);
    float ab = dot(a, b);
    float bb = dot(b, b);
    float det = aa * bb - ab * ab;
    vec3 next = vec3(0.0f);
    if (det > SPEC_RH06_ILL_CONDITIONED * aa * bb) {
      float alpha = (ab * dot(b, c) - bb * dot(a, c)) / det;
      float beta = (ab * dot(a, c) - aa * dot(b, c)) / det;
      next = safeNormalize(alpha * tri.a.direction + beta * tri.b.direction +
                           (1.0f - alpha - beta) * tri.c.direction);
    }
    if (dot(next, next) == 0.0f) {
      uint slot = worstVertex(tri, newest);
      if (canBacktrack) {
        // Backtrack in time: the last discarded sample returns.
        tri = replaceVertex(tri, slot, discarded);
        canBacktrack = false;
      } else {
        // Nothing to bring back: rebuild the worst sample off the line of the others.
        uint u = slot == 0u ? 1u : 0u;
        uint v = slot == 2u ? 1u : 2u;
        vec3 apex = equilateralApex(triangleVertex(tri, u).direction, triangleVertex(tri, v).direction);
        tri = replaceVertex(tri, slot, samplePath(p, vertex, apex SPEC_REFLECTOR_ARG));
      }
      newest = slot;
      continue;
    }
    uint slot = worstVertex(tri, 3u);
    discarded = triangleVertex(tri, slot);
    canBacktrack = true;
    tri = replaceVertex(tri, slot, samplePath(p, vertex, next SPEC_REFLECTOR_ARG));
    newest = slot;
  }
  state.best = triangleVertex(tri, bestVertex(tri));
  return state;
}

SPEC_SHARED_END

#endif

#ifndef SPECULAR_SHARED_SOLVER_ROBUST_H
#define SPECULAR_SHARED_SOLVER_ROBUST_H
// The `robust` solver: a damped Newton iteration on the path-length gradient in
// the tangent plane at the current direction d, with a 2x2 Hessian (closed form
// on the analytic sphere, forward differences elsewhere) and a backtracking
// line search. Merit: the path length itself on a convex mirror (the reflection
// is its minimum there, so the search cannot be drawn to a saddle); the squared
// gradient norm on a concave one (where the reflection can be a minimum, a
// maximum or a saddle; the Newton step descends |g|^2 whatever the Hessian's
// signs) and on a cube map (whose r and grad r are interpolated separately).
// It stops when a full Newton step moves P by less than the tolerance in pixels
// (tighter near the silhouette) and the gradient agrees that P is that close.
#include "shared/solver_surface.h"

SPEC_SHARED_BEGIN

#define SPEC_ROBUST_MAX_STEP 0.5f         // radians: one step never jumps across the reflector
#define SPEC_ROBUST_LINE_SEARCH_STEPS 8u  // halvings before giving up on a direction
#define SPEC_ROBUST_FD_MIN 2.0e-4f        // finite-difference step bounds, radians
#define SPEC_ROBUST_FD_MAX 2.0e-3f
#define SPEC_ROBUST_FD_FLOOR 1.0e-6f     // below this, float gradients differ by noise only
#define SPEC_ROBUST_GRAZING_FLOOR 0.02f   // the tightest stop rule, as a fraction of the tolerance

// A symmetric 2x2 matrix [xx xy; xy yy] with its eigenvalues.
struct Hessian2 {
  float xx;
  float xy;
  float yy;
  float smallEigen;
  float largeEigen;
};

SPEC_FN Hessian2 makeHessian2(float xx, float xy, float yy) {
  Hessian2 h;
  h.xx = xx;
  h.xy = xy;
  h.yy = yy;
  float mean = 0.5f * (xx + yy);
  float spread = sqrt(0.25f * (xx - yy) * (xx - yy) + xy * xy);
  h.smallEigen = mean - spread;
  h.largeEigen = mean + spread;
  return h;
}

// Solves [xx xy; xy yy] s = r; the caller guarantees a safe determinant.
SPEC_FN vec2 solve2(float xx, float xy, float yy, vec2 r) {
  float det = xx * yy - xy * xy;
  return vec2(yy * r.x - xy * r.y, xx * r.y - xy * r.x) / det;
}

// The path length's Hessian in the tangent basis at s.direction: closed form on
// the analytic sphere, else forward differences of the gradient (two more
// samples), symmetrised.
SPEC_FN Hessian2 pathHessian(SolverParams p, vec3 vertex, PathSample s, float step SPEC_REFLECTOR_PARAM) {
  TangentBasis basis = tangentBasis(s.direction);
  if (p.kinds.y == SPEC_REFLECTOR_SPHERE) {
    // Closed form for P = O + R d: the Euclidean Hessian R^2 sum (I - u u^T) / |PX|
    // over X = E, V (u the unit vector from X to P), minus the radial part of the
    // gradient R (u_E + u_V) . d on the diagonal (the sphere's curvature).
    float radius = p.shape.w;
    vec3 fromEye = s.point - vec3(p.eye);
    vec3 fromVertex = s.point - vertex;
    float eyeDistance = max(length(fromEye), 1.0e-30f);
    float vertexDistance = max(length(fromVertex), 1.0e-30f);
    vec3 a = fromEye / eyeDistance;
    vec3 b = fromVertex / vertexDistance;
    float radial = radius * dot(a + b, s.direction);
    float a1 = dot(a, basis.t1), a2 = dot(a, basis.t2), b1 = dot(b, basis.t1), b2 = dot(b, basis.t2);
    float r2 = radius * radius;
    return makeHessian2(r2 * ((1.0f - a1 * a1) / eyeDistance + (1.0f - b1 * b1) / vertexDistance) - radial,
                        -r2 * (a1 * a2 / eyeDistance + b1 * b2 / vertexDistance),
                        r2 * ((1.0f - a2 * a2) / eyeDistance + (1.0f - b2 * b2) / vertexDistance) - radial);
  }
  vec2 g = vec2(dot(s.gradient, basis.t1), dot(s.gradient, basis.t2));
  PathSample s1 = samplePath(p, vertex, normalize(s.direction + step * basis.t1) SPEC_REFLECTOR_ARG);
  PathSample s2 = samplePath(p, vertex, normalize(s.direction + step * basis.t2) SPEC_REFLECTOR_ARG);
  float xx = (dot(s1.gradient, basis.t1) - g.x) / step;
  float yy = (dot(s2.gradient, basis.t2) - g.y) / step;
  float xy = 0.5f * ((dot(s1.gradient, basis.t2) - g.y) + (dot(s2.gradient, basis.t1) - g.x)) / step;
  return makeHessian2(xx, xy, yy);
}

// The Newton step in tangent coordinates for gradient g and Hessian h; with
// `concave`, the Levenberg-Marquardt step on |g|^2 instead.
SPEC_FN vec2 newtonStep(Hessian2 h, vec2 g, bool concave) {
  float scale = max(abs(h.smallEigen), abs(h.largeEigen));
  if (!(scale > 0.0f)) return -g;  // flat: plain gradient descent (the step is clamped later)
  if (!concave) {
    // Shift the spectrum to positive definite: a descent direction for the path length.
    float shift = max(0.0f, 1.0e-3f * scale - h.smallEigen);
    return solve2(h.xx + shift, h.xy, h.yy + shift, -g);
  }
  // Levenberg-Marquardt on |g|^2: (H^2 + mu I) s = -H g, a descent direction
  // for |g|^2 even where H is singular.
  float mu = 1.0e-6f * scale * scale;
  float xx = h.xx * h.xx + h.xy * h.xy + mu;
  float xy = h.xy * (h.xx + h.yy);
  float yy = h.xy * h.xy + h.yy * h.yy + mu;
  vec2 hg = vec2(h.xx * g.x + h.xy * g.y, h.xy * g.x + h.yy * g.y);
  return solve2(xx, xy, yy, -hg);
}

// Whether a line-search trial improves on the current sample. On a convex
// mirror the path length must not grow beyond its float noise (a few ulps of
// l), and a trial within that noise counts when its gradient is smaller: at
// grazing incidence l is too flat along the line of sight for float to see it
// decrease, while the gradient still resolves the minimum.
SPEC_FN bool improves(PathSample trial, PathSample current, bool gradientMerit) {
  float gradientTrial = dot(trial.gradient, trial.gradient);
  float gradientCurrent = dot(current.gradient, current.gradient);
  if (gradientMerit) return gradientTrial < gradientCurrent;
  if (trial.pathLength < current.pathLength) return true;
  return trial.pathLength <= current.pathLength * (1.0f + 1.0e-6f) && gradientTrial < gradientCurrent;
}

// The result of an iterative solve before classification.
struct SolveState {
  PathSample best;  // the current estimate
  uint iterations;
  bool converged;
};

// `feature`: the angular size (radians) of the sharpest feature of the path
// length, bounding the finite-difference step from above.
SPEC_FN SolveState solveRobust(SolverParams p, vec3 vertex, vec3 start, float feature SPEC_REFLECTOR_PARAM) {
  bool concave = p.kinds.z == SPEC_MIRROR_INSIDE;
  // A cube map interpolates r and grad r separately, so near texel and face
  // seams the sampled r is not exactly the integral of the sampled gradient:
  // search on the gradient, which the Newton step is consistent with.
  bool gradientMerit = concave || p.kinds.y == SPEC_REFLECTOR_CUBE_MAP;
  float tolerance = p.origin.w;
  SolveState state;
  state.best = samplePath(p, vertex, start SPEC_REFLECTOR_ARG);
  state.iterations = 0u;
  state.converged = false;
  float fdMax = clamp(0.1f * feature, SPEC_ROBUST_FD_FLOOR, SPEC_ROBUST_FD_MAX);
  float fdMin = min(SPEC_ROBUST_FD_MIN, fdMax);
  float fdStep = fdMax;
  // Switched on when the shifted Newton step stalls under the gradient merit.
  bool descendGradient = false;
  while (state.iterations < p.kinds.w && !state.converged) {
    state.iterations += 1u;
    PathSample s = state.best;
    TangentBasis basis = tangentBasis(s.direction);
    vec2 g = vec2(dot(s.gradient, basis.t1), dot(s.gradient, basis.t2));
    Hessian2 h = pathHessian(p, vertex, s, fdStep SPEC_REFLECTOR_ARG);

    vec2 step2 = newtonStep(h, g, concave || descendGradient);
    vec3 step = step2.x * basis.t1 + step2.y * basis.t2;
    // A sample that overflowed (a degenerate Hessian, a surface evaluated off
    // its range) gives no direction to go: keep the best point, unconverged.
    if (!isFinite3(step)) break;
    float stepLength = length(step);
    if (!(stepLength <= SPEC_ROBUST_MAX_STEP)) step *= SPEC_ROBUST_MAX_STEP / max(stepLength, 1.0e-30f);

    // Near the silhouette, whether E and V see P flips when P moves by about
    // facing * r, so the stop rule tightens there (down to a floor above float noise).
    float distanceToEye = max(length(vec3(p.eye) - s.point), 1.0e-30f);
    float grazingPx = max(s.facing, 0.0f) * s.radius * p.eye.w / distanceToEye;
    float stopPx = clamp(grazingPx, SPEC_ROBUST_GRAZING_FLOOR * tolerance, tolerance);

    // A short step proves nothing where the step is damped (a Hessian singular
    // along g): d is at least |g| / |largest eigenvalue| radians, P that times r,
    // from the solution.
    float gradientPx = length(g) * s.radius * p.eye.w / (max(abs(h.smallEigen), abs(h.largeEigen)) * distanceToEye);
    bool gradientSmall = gradientPx <= stopPx;

    // Backtrack along the step until the merit decreases. A full step already
    // under the tolerance is taken as it is and ends the solve: near the solution
    // the Newton step is the best estimate, and float noise can hide its decrease.
    float t = 1.0f;
    float fullStepPx = 3.0e38f;  // until the full step is sampled: proves nothing
    for (uint k = 0u; k <= SPEC_ROBUST_LINE_SEARCH_STEPS; ++k) {
      vec3 towards = s.direction + t * step;
      if (!(dot(towards, towards) > 0.0f)) {  // a step straight through O: no direction
        t *= 0.5f;
        continue;
      }
      PathSample trial = samplePath(p, vertex, normalize(towards) SPEC_REFLECTOR_ARG);
      if (k == 0u) fullStepPx = pixelDistance(p, trial.point, s.point);
      bool subPixel = k == 0u && fullStepPx < stopPx && gradientSmall;
      if (subPixel || improves(trial, s, gradientMerit)) {
        state.best = trial;
        state.converged = subPixel;
        break;
      }
      t *= 0.5f;
    }
    if (t < 1.0f / float(1u << SPEC_ROBUST_LINE_SEARCH_STEPS) && gradientMerit && !descendGradient &&
        h.smallEigen < 0.0f) {
      // Where H is indefinite (a star-shaped mesh's non-convex parts: a
      // teapot's neck, its base beside a vertex almost touching it) the shifted
      // Newton step descends the path length but not |g|^2, so the search
      // stalls. Retry from here with the Levenberg-Marquardt step, which
      // descends |g|^2 whatever H's signs.
      descendGradient = true;
      continue;
    }
    if (t < 1.0f / float(1u << SPEC_ROBUST_LINE_SEARCH_STEPS)) {
      // Stalled: float can resolve no further descent. Converged if the Newton
      // step says P is already within the tolerance (the tightened grazing
      // rule can ask for more than float gives), otherwise not.
      state.converged = fullStepPx < tolerance && gradientPx <= tolerance;
      break;
    }
    fdStep = clamp(0.25f * t * min(stepLength, SPEC_ROBUST_MAX_STEP), fdMin, fdMax);
  }
  return state;
}

SPEC_SHARED_END

#endif

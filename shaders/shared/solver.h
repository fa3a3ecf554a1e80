#ifndef SPECULAR_SHARED_SOLVER_H
#define SPECULAR_SHARED_SOLVER_H
// The per-vertex reflection solver, written once for the compute shader and
// the C++ twin: input checks, the chosen iteration (solver_robust.h or
// solver_rh06.h) and the classification of its answer. See solver_surface.h
// for what the includer must define. No NaN leaves solveVertex.
#include "shared/solver_rh06.h"

SPEC_SHARED_BEGIN

// |V - P| below this fraction of r: V touches the reflector and is its own reflection.
#define SPEC_SOLVER_TOUCHING 1.0e-6f
// Concave mirror: an extremum whose smaller Hessian eigenvalue (in magnitude)
// is below this fraction of the larger is near a caustic, where reflections
// meet and move wildly (paper, section 4.4); one whose eigenvalues differ in
// sign is a saddle, unstable too unless SPEC_SOLVER_SADDLE_REFLECTS.
#define SPEC_SOLVER_UNSTABLE_RATIO 0.02f

SPEC_FN SolverResult makeResult(vec3 point, float pathLength, uint iterations, uint status) {
  SolverResult result;
  result.pointLength = vec4(point, pathLength);
  result.iterations = iterations;
  result.status = status;
  result.reserved0 = 0u;
  result.reserved1 = 0u;
  return result;
}

// True when a point at `distance` from O, where the surface is at `radius`
// along the same ray, lies strictly on the reflecting side.
SPEC_FN bool onReflectingSide(SolverParams p, float distance, float radius) {
  return p.kinds.z == SPEC_MIRROR_INSIDE ? distance < radius : distance > radius;
}

// A visible reflection lies where E sees the surface: on a sphere, the cap
// dot(d, towardsEye) > r / |EO|. Beyond that horizon the path length is not
// convex and Newton creeps back only linearly, so a start beyond it is pulled
// back along its arc to just inside (approximately, on other shapes).
SPEC_FN vec3 withinHorizon(vec3 start, vec3 towardsEye, float horizonCosine) {
  float inside = min(horizonCosine + 0.02f * (1.0f - horizonCosine), 1.0f);
  if (dot(start, towardsEye) >= inside) return start;
  vec3 across = safeNormalize(start - dot(start, towardsEye) * towardsEye);
  return normalize(inside * towardsEye + sqrt(max(1.0f - inside * inside, 0.0f)) * across);
}

// The clip of an open reflector: how far `point` lies beyond the plane that
// bounds the existing part (positive: on the missing part). Zero normal: none.
SPEC_FN vec3 clipNormal(SolverParams p) { return vec3(p.toUnit0.w, p.toUnit1.w, p.toUnit2.w); }

SPEC_FN float clipExcess(SolverParams p, vec3 point) {
  return dot(clipNormal(p), point - vec3(p.origin)) - p.clipOffset;
}

// Where to start on the existing part of an open reflector: the projection A
// of V when A exists (near V the mirror is almost a plane, with one reflection
// close to A), else `start` turned about O towards -n until its point lies a
// quarter of the way from the rim to the far pole (approximately, on other than
// a sphere about O).
SPEC_FN vec3 startWithinClip(SolverParams p, vec3 start, float radius, vec3 projection, vec3 towardsVertex) {
  if (clipExcess(p, projection) <= 0.0f) return towardsVertex;
  vec3 n = clipNormal(p);
  float rim = clamp(p.clipOffset / radius, -1.0f, 1.0f);
  float inside = rim - 0.25f * (1.0f + rim);
  vec3 across = safeNormalize(start - dot(start, n) * n);
  if (dot(across, across) == 0.0f) across = tangentBasis(n).t1;
  return normalize(inside * n + sqrt(max(1.0f - inside * inside, 0.0f)) * across);
}

// True for a point the solver can take: finite, and no coordinate beyond
// SPEC_SOLVER_MAX_COORDINATE (so differences and squared lengths stay finite).
SPEC_FN bool solvablePoint(vec3 x) {
  vec3 magnitude = abs(x);
  return isFinite3(x) && max(magnitude.x, max(magnitude.y, magnitude.z)) <= SPEC_SOLVER_MAX_COORDINATE;
}

// Cosine margin for float noise in the solver's facing (computed from unit
// vectors to about 1e-6; the ellipsoid's implicit normal is less exact).
#define SPEC_SOLVER_SHADOW_MARGIN 1.0e-3f

// True when V (relative to O) has no visible reflection, decided without
// iterating: the segment EV passes through the reflector's inscribed ball
// about O (V in the eye's shadow of a convex mirror, seen from outside).
// Why: at any P with outward normal n the tangent plane n . x = h (h >= the
// ball's radius `inner`, the body being convex) has the whole body on its
// inner side, and some point of EV lies at n . x <= |closest point to O|; so E
// or V lies at least gap = inner - closest behind it, and its facing is at
// most -gap / (its distance from O + `outer`, the body's largest radius). The
// exit is taken only where that beats the solver's own visibility slack at
// any P (solveAroundOrigin), so the status is the one iterating would give.
// Not for cube maps (a star-shaped mesh may be non-convex and show points
// behind it) nor for a concave mirror.
SPEC_FN bool inEyeShadow(SolverParams p, vec3 vertex) {
  if ((p.flags & SPEC_SOLVER_SHADOW_EXIT) == 0u || p.kinds.z != SPEC_MIRROR_OUTSIDE ||
      p.kinds.y == SPEC_REFLECTOR_CUBE_MAP)
    return false;
  float inner = p.shape.w;  // the sphere about O the solver models
  float outer = p.shape.w;
  if (p.kinds.y == SPEC_REFLECTOR_ELLIPSOID) {
    // The rows of M have lengths 1 / radii; O lies |c - O| from the centre.
    float offset = length(vec3(p.shape));
    float shortest = min(length(vec3(p.toUnit0)), min(length(vec3(p.toUnit1)), length(vec3(p.toUnit2))));
    float longest = max(length(vec3(p.toUnit0)), max(length(vec3(p.toUnit1)), length(vec3(p.toUnit2))));
    inner = 1.0f / longest - offset;
    outer = 1.0f / shortest + offset;
  }
  if (!(inner > 0.0f)) return false;
  vec3 eye = vec3(p.eye);
  vec3 along = vertex - eye;
  float t = clamp(-dot(eye, along) / max(dot(along, along), 1.0e-30f), 0.0f, 1.0f);
  float gap = inner - length(eye + t * along);
  if (!(gap > 0.0f)) return false;
  float eyeReach = length(eye) + outer;
  float farthest = max(eyeReach, length(vertex) + outer);
  // The solver's slack at P: tolerance * |EP| / (pixels per radian * r(P)).
  float slack = p.origin.w * eyeReach / (p.eye.w * inner);
  return gap > (slack + SPEC_SOLVER_SHADOW_MARGIN) * farthest;
}

// The status of an iterative solve's answer (relative to O): converged or
// not, no reflection where E or V lies behind the tangent plane at P or P
// lies on the clipped-off part, unstable in a concave mirror's middle zone.
SPEC_FN SolverResult classifySolve(SolverParams p, vec3 vertex, SolveState state SPEC_REFLECTOR_PARAM) {
  PathSample s = state.best;
  float pathToVertex = length(vertex - s.point);
  // Float ran out of range on the way: an input the solver cannot take, not a
  // slow solve (nothing an iteration more would fix).
  if (!isFinite3(s.point) || isnan(pathToVertex) || isinf(pathToVertex))
    return makeResult(vec3(0.0f), 0.0f, state.iterations, SPEC_SOLVER_INVALID_INPUT);

  uint status = state.converged ? SPEC_SOLVER_CONVERGED : SPEC_SOLVER_MAX_ITERATIONS;
  // Visibility is decided to the same accuracy as P: moving P by the tolerance
  // (in world units at P) turns the normal by about that over the radius.
  float slack = p.origin.w * length(vec3(p.eye) - s.point) / (p.eye.w * s.radius);
  if (s.facing < -slack) {
    status = SPEC_SOLVER_NO_REFLECTION;
  } else if (status == SPEC_SOLVER_CONVERGED && p.kinds.z == SPEC_MIRROR_INSIDE) {
    Hessian2 h = pathHessian(p, vertex, s, SPEC_ROBUST_FD_MIN SPEC_REFLECTOR_ARG);
    float small = min(abs(h.smallEigen), abs(h.largeEigen));
    float large = max(abs(h.smallEigen), abs(h.largeEigen));
    bool saddle = h.smallEigen * h.largeEigen <= 0.0f && (p.flags & SPEC_SOLVER_SADDLE_REFLECTS) == 0u;
    if (saddle || small < SPEC_SOLVER_UNSTABLE_RATIO * large) status = SPEC_SOLVER_UNSTABLE;
  }
  // The same accuracy decides whether P lies on the part of the surface that exists.
  if (clipExcess(p, s.point) > slack * s.radius) status = SPEC_SOLVER_NO_REFLECTION;
  return makeResult(s.point, pathToVertex, state.iterations, status);
}

// solveVertex in the frame centred on O (p.origin.xyz is zero; vertex, eye and
// shape centre are relative to O): the result's P is relative to O as well.
// `warmStart`: a unit direction from O to start from instead of the arc (the
// robust solver only), or zero.
SPEC_FN SolverResult solveAroundOrigin(SolverParams p, vec3 vertex, vec3 warmStart SPEC_REFLECTOR_PARAM) {
  vec3 origin = vec3(p.origin);
  float eyeDistance = length(vec3(p.eye) - origin);
  float vertexDistance = length(vertex - origin);
  vec3 towardsEye = eyeDistance > 0.0f ? (vec3(p.eye) - origin) / eyeDistance : vec3(0.0f, 0.0f, 1.0f);
  vec3 towardsVertex = vertexDistance > 0.0f ? (vertex - origin) / vertexDistance : towardsEye;
  SurfaceSample atVertex = evaluateSurface(p, towardsVertex SPEC_REFLECTOR_ARG);
  float eyeRadius = evaluateSurface(p, towardsEye SPEC_REFLECTOR_ARG).radius;
  vec3 projection = origin + atVertex.radius * towardsVertex;
  float height = abs(vertexDistance - atVertex.radius);
  if (height <= SPEC_SOLVER_TOUCHING * atVertex.radius)
    return makeResult(projection, height, 0u, SPEC_SOLVER_CONVERGED);
  if (!onReflectingSide(p, vertexDistance, atVertex.radius))
    return makeResult(projection, height, 0u, SPEC_SOLVER_INSIDE);
  if (!onReflectingSide(p, eyeDistance, eyeRadius) || inEyeShadow(p, vertex))
    return makeResult(projection, height, 0u, SPEC_SOLVER_NO_REFLECTION);

  SolveState state;
  if (p.kinds.x == SPEC_SOLVER_RH06) {
    state = solveRh06(p, vertex, towardsVertex, towardsEye SPEC_REFLECTOR_ARG);
  } else {
    // Start on the arc between the projections A of V and B of E (on a sphere
    // the answer lies on it, Ofek): its middle when V and E are far (the exact
    // answer in the limit), moving to A as V comes down to the surface (and to B
    // for E), as a plane mirror would divide AB in the ratio of the heights.
    // The weights eyeHeight / eyeDistance and height / vertexDistance, both
    // multiplied by the two distances and scaled to at most 1: as plain ratios
    // they overflow for an eye or vertex almost at O.
    float eyeHeight = abs(eyeDistance - eyeRadius);
    float towardsVertexWeight = eyeHeight * vertexDistance;
    float towardsEyeWeight = height * eyeDistance;
    float largestWeight = max(towardsVertexWeight, towardsEyeWeight);
    vec3 start = largestWeight > 0.0f ? safeNormalize((towardsVertexWeight / largestWeight) * towardsVertex +
                                                      (towardsEyeWeight / largestWeight) * towardsEye)
                                      : vec3(0.0f);
    if (dot(start, start) == 0.0f) start = tangentBasis(towardsEye).t1;  // V behind O
    if (dot(warmStart, warmStart) > 0.0f) start = warmStart;
    if (p.kinds.z == SPEC_MIRROR_OUTSIDE) start = withinHorizon(start, towardsEye, eyeRadius / eyeDistance);
    // Finite differences must resolve the sharpest feature: the kink of |PV|
    // (or |EP|) over a width of about the height of V (or E).
    float feature = min(height, eyeHeight) / atVertex.radius;
    // An open reflector: a start on the missing part would converge to a
    // stationary point there (on a closed concave mirror it often does), and a
    // solve that still ends there is tried again from the existing part (from
    // startWithinClip, then from the far pole -n), since a concave mirror can
    // have several reflections.
    bool clipped = dot(clipNormal(p), clipNormal(p)) > 0.0f;
    vec3 insideStart = start;
    if (clipped) {
      float startRadius = evaluateSurface(p, start SPEC_REFLECTOR_ARG).radius;
      insideStart = startWithinClip(p, start, startRadius, projection, towardsVertex);
      if (clipExcess(p, origin + startRadius * start) > 0.0f) start = insideStart;
    }
    state = solveRobust(p, vertex, start, feature SPEC_REFLECTOR_ARG);
    for (uint retry = 0u; retry < 2u && clipped && clipExcess(p, state.best.point) > 0.0f; ++retry) {
      vec3 again = retry == 0u ? insideStart : -clipNormal(p);
      if (again == start) continue;
      uint spent = state.iterations;
      state = solveRobust(p, vertex, again, feature SPEC_REFLECTOR_ARG);
      state.iterations += spent;
    }
  }

  return classifySolve(p, vertex, state SPEC_REFLECTOR_ARG);
}

// Whether the vertex, E, O and the shape's centre are points the solver can take.
SPEC_FN bool solvableInputs(SolverParams p, vec3 vertex) {
  return solvablePoint(vertex) && solvablePoint(vec3(p.eye)) && solvablePoint(vec3(p.origin)) &&
         solvablePoint(vec3(p.shape));
}

// `p` in the frame centred on its O.
SPEC_FN SolverParams paramsAroundOrigin(SolverParams p) {
  vec3 origin = vec3(p.origin);
  SolverParams local = p;
  local.eye = vec4(vec3(p.eye) - origin, p.eye.w);
  local.origin = vec4(vec3(0.0f), p.origin.w);
  local.shape = vec4(vec3(p.shape) - origin, p.shape.w);
  return local;
}

// A result solved around O back in world space (invalid input has no point to move).
SPEC_FN SolverResult resultInWorld(SolverResult result, vec3 origin) {
  if (result.status != SPEC_SOLVER_INVALID_INPUT)
    result.pointLength = vec4(vec3(result.pointLength) + origin, result.pointLength.w);
  return result;
}

// Solves in the frame centred on the reflector's O: world coordinates are
// subtracted before anything else, so the float precision of every step
// follows the reflector's size and the distances to it, not the distance from
// the world origin (at 1e5 from the origin a float step is 0.008, a hundredth
// of a unit sphere's radius; relative to O it is 1e-7 of it). A non-finite or
// huge vertex, eye or O is invalid input, as is a solve whose path length
// leaves float's range.
SPEC_FN SolverResult solveVertexFrom(SolverParams p, vec3 vertex, vec3 warmStart SPEC_REFLECTOR_PARAM) {
  vec3 origin = vec3(p.origin);
  if (!solvableInputs(p, vertex)) return makeResult(vec3(0.0f), 0.0f, 0u, SPEC_SOLVER_INVALID_INPUT);
  return resultInWorld(solveAroundOrigin(paramsAroundOrigin(p), vertex - origin, warmStart SPEC_REFLECTOR_ARG),
                       origin);
}

SPEC_FN SolverResult solveVertex(SolverParams p, vec3 vertex SPEC_REFLECTOR_PARAM) {
  return solveVertexFrom(p, vertex, vec3(0.0f) SPEC_REFLECTOR_ARG);
}

SPEC_SHARED_END

#endif

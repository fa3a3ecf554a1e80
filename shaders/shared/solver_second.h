#ifndef SPECULAR_SHARED_SOLVER_SECOND_H
#define SPECULAR_SHARED_SOLVER_SECOND_H
// A concave mirror's second reflection of a vertex (severalReflections): seen
// from inside, a sphere always has at least two stationary points of the path
// length |EP| + |PV| (its minimum and its maximum, and up to two more), and
// solveVertex returns one, the one its start leads to. Every stationary point
// of a sphere lies on the great circle through the directions of E and V from
// O (the normal at P lies in the plane of O, E and V), so the circle, sampled
// at SPEC_SECOND_CIRCLE_SAMPLES directions, brackets each one where the path
// length's derivative along it changes sign; the robust solver then starts
// from each bracket's zero of that derivative, the first's bracket skipped,
// and the first answer that is a reflection the first solve did not find (more
// than twice the tolerance from it on screen) is the second. On an ellipsoid
// the stationary points lie near that circle and the solve leaves it. Analytic
// reflectors only (a cube map's are neither on the circle nor cheap to sample).
#include "shared/solver.h"

SPEC_SHARED_BEGIN

// On random vertices in a bowl (the lower half of a sphere, 905 with two or
// more reflections on it) the second solve found the other in 684 of them
// from at most 1 bracket, 881 from 2, 902 from 3; 3 from 12 samples: 881,
// from 48: 905 (the bowl scene's near ball: all from the first bracket).
#define SPEC_SECOND_CIRCLE_SAMPLES 24u  // 15 degrees apart
#define SPEC_SECOND_MAX_SOLVES 3u       // brackets solved from at most
#define SPEC_SECOND_SAME_POINT 1.0e-5f  // of the radius: closer is the first reflection again

// The second reflection relative to O (p around O, as solveAroundOrigin), next
// to `first` (solveAroundOrigin's answer, also relative to O). No reflection
// when none is found; `inside` when V is on the non-reflecting side.
SPEC_FN SolverResult solveSecondAroundOrigin(SolverParams p, vec3 vertex, SolverResult first SPEC_REFLECTOR_PARAM) {
  vec3 firstPoint = vec3(first.pointLength);
  // Decided without iterating: V behind the mirror or the eye beyond it (no
  // point reflects), or V touching it (its own reflection; one elsewhere is
  // left out).
  if (first.iterations == 0u || first.status == SPEC_SOLVER_INVALID_INPUT || first.status == SPEC_SOLVER_INSIDE) {
    bool kept = first.status == SPEC_SOLVER_INSIDE || first.status == SPEC_SOLVER_INVALID_INPUT;
    return makeResult(firstPoint, first.pointLength.w, 0u, kept ? first.status : SPEC_SOLVER_NO_REFLECTION);
  }
  float eyeDistance = length(vec3(p.eye));
  float vertexDistance = length(vertex);
  // As solveAroundOrigin: an eye or vertex at O looks along +z or towards the eye.
  vec3 u = eyeDistance > 0.0f ? vec3(p.eye) / eyeDistance : vec3(0.0f, 0.0f, 1.0f);
  vec3 towardsVertex = vertexDistance > 0.0f ? vertex / vertexDistance : u;
  vec3 firstDirection = safeNormalize(firstPoint);
  // The circle's second axis: towards V, else (E, O and V in a line: every
  // great circle through them holds stationary points) towards the first.
  vec3 w = safeNormalize(towardsVertex - dot(towardsVertex, u) * u);
  if (dot(w, w) == 0.0f) w = safeNormalize(firstDirection - dot(firstDirection, u) * u);
  if (dot(w, w) == 0.0f) w = tangentBasis(u).t1;
  float height = abs(vertexDistance - evaluateSurface(p, towardsVertex SPEC_REFLECTOR_ARG).radius);
  float eyeHeight = abs(eyeDistance - evaluateSurface(p, u SPEC_REFLECTOR_ARG).radius);
  float feature = min(height, eyeHeight) / evaluateSurface(p, firstDirection SPEC_REFLECTOR_ARG).radius;

  float spacing = 6.28318531f / float(SPEC_SECOND_CIRCLE_SAMPLES);
  float firstAngle = atan(dot(firstDirection, w), dot(firstDirection, u));
  uint spent = 0u;
  uint solves = 0u;
  // The derivative dl/dtheta at theta along cos(theta) u + sin(theta) w.
  vec3 along = w;
  PathSample previous = samplePath(p, vertex, u SPEC_REFLECTOR_ARG);
  float previousSlope = dot(previous.gradient, along);
  for (uint k = 1u; k <= SPEC_SECOND_CIRCLE_SAMPLES && solves < SPEC_SECOND_MAX_SOLVES; ++k) {
    float angle = spacing * float(k);
    vec3 d = cos(angle) * u + sin(angle) * w;
    along = -sin(angle) * u + cos(angle) * w;
    PathSample s = samplePath(p, vertex, normalize(d) SPEC_REFLECTOR_ARG);
    float slope = dot(s.gradient, along);
    bool bracket = (previousSlope < 0.0f) != (slope < 0.0f);
    bool existing = clipExcess(p, previous.point) <= 0.0f || clipExcess(p, s.point) <= 0.0f;
    float zero = angle - spacing * slope / (slope - previousSlope);  // linear in between
    // The first's own bracket: its answer lies within it.
    float offset = abs(mod(zero - firstAngle + 9.42477796f, 6.28318531f) - 3.14159265f);
    previous = s;
    previousSlope = slope;
    if (!bracket || !existing || offset < 0.25f * spacing) continue;
    ++solves;
    vec3 start = normalize(cos(zero) * u + sin(zero) * w);
    SolveState state = solveRobust(p, vertex, start, feature SPEC_REFLECTOR_ARG);
    spent += state.iterations;
    SolverResult second = classifySolve(p, vertex, state SPEC_REFLECTOR_ARG);
    bool found = second.status == SPEC_SOLVER_CONVERGED || second.status == SPEC_SOLVER_UNSTABLE;
    // Two answers of one reflection lie within the tolerance of it each, and
    // within float noise of it (SPEC_SECOND_SAME_POINT of the radius: 0.002 px
    // at a unit sphere 3 away at 512 px, so it bites only for a tolerance
    // smaller than float resolves).
    vec3 secondPoint = vec3(second.pointLength);
    bool apart = pixelDistance(p, firstPoint, secondPoint) > 2.0f * p.origin.w &&
                 length(secondPoint - firstPoint) > SPEC_SECOND_SAME_POINT * length(firstPoint);
    if (found && apart) {
      second.iterations = spent;
      return second;
    }
  }
  return makeResult(firstPoint, first.pointLength.w, spent, SPEC_SOLVER_NO_REFLECTION);
}

// solveSecondAroundOrigin in world space, as solveVertexFrom: `first` is
// solveVertex's answer for the same vertex. Always the robust solver, and a
// saddle counts as a reflection (a second image usually is one:
// SPEC_SOLVER_SADDLE_REFLECTS).
SPEC_FN SolverResult solveSecondVertex(SolverParams p, vec3 vertex, SolverResult first SPEC_REFLECTOR_PARAM) {
  p.kinds.x = SPEC_SOLVER_ROBUST;
  p.flags |= SPEC_SOLVER_SADDLE_REFLECTS;
  vec3 origin = vec3(p.origin);
  if (!solvableInputs(p, vertex)) return makeResult(vec3(0.0f), 0.0f, 0u, SPEC_SOLVER_INVALID_INPUT);
  SolverResult local = first;
  local.pointLength = vec4(vec3(first.pointLength) - origin, first.pointLength.w);
  return resultInWorld(solveSecondAroundOrigin(paramsAroundOrigin(p), vertex - origin, local SPEC_REFLECTOR_ARG),
                       origin);
}

SPEC_SHARED_END

#endif

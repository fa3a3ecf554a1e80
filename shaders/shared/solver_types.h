#ifndef SPECULAR_SHARED_SOLVER_TYPES_H
#define SPECULAR_SHARED_SOLVER_TYPES_H
// The reflection solver's constants and std430 layouts, shared by the compute
// shader and the C++ twin (reflection/solver/) so the two cannot disagree.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

// SolverResult::status
#define SPEC_SOLVER_CONVERGED 0u       // the last step moved P less than the tolerance in pixels
#define SPEC_SOLVER_MAX_ITERATIONS 1u  // ran out of iterations; P is the best estimate
#define SPEC_SOLVER_NO_REFLECTION 2u   // E or V lies behind the tangent plane at P, or P lies
                                       // on the clipped-off part: nothing seen
#define SPEC_SOLVER_INSIDE 3u          // V is on the non-reflecting side of the surface
#define SPEC_SOLVER_INVALID_INPUT 4u   // a non-finite vertex
#define SPEC_SOLVER_UNSTABLE 5u        // concave mirror: P is a saddle or a near-degenerate
                                       // extremum (the middle zone of the paper's 4.4)
#define SPEC_SOLVER_STATUS_COUNT 6u

// Beyond this coordinate magnitude squared lengths overflow float: a vertex,
// eye, O or shape centre past it is invalid_input (and the host refuses such an eye).
#define SPEC_SOLVER_MAX_COORDINATE 1.0e18f

// SolverParams::kinds.x: the algorithm.
#define SPEC_SOLVER_ROBUST 0u  // damped Newton in the tangent plane, line search
#define SPEC_SOLVER_RH06 1u    // the paper's triangle secant method (section 3.3.3)

// SolverParams::kinds.y: how r(d) and its gradient are evaluated.
#define SPEC_REFLECTOR_SPHERE 0u     // closed form; O is the sphere's centre, radius in shape.w
#define SPEC_REFLECTOR_ELLIPSOID 1u  // closed form; O anywhere inside the ellipsoid
#define SPEC_REFLECTOR_CUBE_MAP 2u   // one RGBA32F cube-map read: (r, grad r) in world units

// SolverParams::kinds.z: which side of the surface reflects.
#define SPEC_MIRROR_OUTSIDE 0u  // a convex mirror seen from outside (the usual case)
#define SPEC_MIRROR_INSIDE 1u   // the inner face reflects: E and V lie inside (a bowl)

// Everything one dispatch needs: 128 bytes, so it also fits the push-constant
// minimum (maxPushConstantsSize >= 128).
struct SolverParams {
  vec4 eye;         // xyz: E (world); w: pixels per radian at the eye (the stop rule's scale)
  vec4 origin;      // xyz: O, centre of the star-shaped parameterisation; w: tolerance in pixels
  vec4 shape;       // xyz: ellipsoid / sphere centre; w: sphere radius
  vec4 toUnit0;     // xyz: rows of M = diag(1/radii) * axes^T: M (x - centre) maps the
  vec4 toUnit1;     // ellipsoid onto the unit sphere; w of the three rows: the clip's
  vec4 toUnit2;     // unit normal n (zero: no clip), see clipOffset
  uvec4 kinds;      // x: SPEC_SOLVER_*, y: SPEC_REFLECTOR_*, z: SPEC_MIRROR_*, w: max iterations
  uvec2 counts;     // x: vertex count; y: first vertex of this dispatch
  float clipOffset; // an open reflector (a bowl) is the part n . (P - O) <= clipOffset of
                    // its closed surface; a P beyond it is no reflection
  uint flags;       // SPEC_SOLVER_WARM_* (0: a cold solve) and SPEC_SOLVER_SHADOW_EXIT
};

// SolverParams::flags: warm start (solver_warm_start.h).
#define SPEC_SOLVER_WARM_KEEP 1u  // keep each answer's direction from O in SolverResult::reserved0/1
#define SPEC_SOLVER_WARM_USE 2u   // start from the kept direction where still valid
// SolverParams::flags: a vertex whose segment to the eye passes through a
// convex closed-form reflector seen from outside ends no_reflection before
// iterating (solver.h, inEyeShadow); makeSolverParams sets it.
#define SPEC_SOLVER_SHADOW_EXIT 4u
// SolverParams::flags: several reflections on a concave mirror (shared/solver_second.h).
// A saddle of the path length whose Hessian is far from singular is a
// reflection like a minimum or a maximum (a concave mirror's second image of
// a vertex usually is one); without this flag every saddle is unstable.
#define SPEC_SOLVER_SADDLE_REFLECTS 8u
// The dispatch solves each vertex's second reflection: its result holds the
// first (solveVertex's) before and the second after (solver_pass.h).
#define SPEC_SOLVER_SECOND_IMAGE 16u
// Warm start only when the vertex (and, checked by the host, the eye) moved
// less than this fraction of its distance from O since the kept answer.
#define SPEC_SOLVER_WARM_MAX_MOTION 0.05f

// One per scene vertex, std430 (32 bytes).
struct SolverResult {
  vec4 pointLength;  // xyz: P (world); w: |PV|, the depth of the reflected vertex
  uint iterations;
  uint status;       // SPEC_SOLVER_*
  uint reserved0;    // with SPEC_SOLVER_WARM_KEEP: the direction of P from O in the
  uint reserved1;    // solve's space, octahedral (two float bit patterns); else 0
};

SPEC_SHARED_END

#endif

#ifndef SPECULAR_SHARED_SOLVER_SURFACE_H
#define SPECULAR_SHARED_SOLVER_SURFACE_H
// The reflector as the solver sees it: a star-shaped surface P(d) = O + r(d) d
// over unit directions d, and the optical path |EP| + |PV| on it with its
// gradient (the paper's equation 1, in 3D vectors, never angles).
//
// The includer defines, before including this header:
//   SPEC_REFLECTOR_PARAM  a trailing parameter declaration (C++: `, const CubeMapView& cube`;
//                         GLSL: empty, the cube map is a global samplerCube)
//   SPEC_REFLECTOR_ARG    the matching trailing argument (C++: `, cube`; GLSL: empty)
//   vec4 sampleReflectorCube(vec3 d SPEC_REFLECTOR_PARAM): (r, grad r) at direction d,
//                         bilinear within a face, as Vulkan's linear cube sampling.
#include "shared/solver_types.h"

SPEC_SHARED_BEGIN

SPEC_FN bool isFinite3(vec3 v) { return !(any(isnan(v)) || any(isinf(v))); }

// v / |v|, or zero for a vector too short to have a direction (never NaN).
SPEC_FN vec3 safeNormalize(vec3 v) {
  float len = length(v);
  return len > 1.0e-30f ? v / len : vec3(0.0f);
}

// An orthonormal tangent basis at the unit vector n (Duff et al. 2017), so the
// solver never needs spherical coordinates and has no pole.
struct TangentBasis {
  vec3 t1;
  vec3 t2;
};

SPEC_FN TangentBasis tangentBasis(vec3 n) {
  float s = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (s + n.z);
  float b = n.x * n.y * a;
  TangentBasis basis;
  basis.t1 = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
  basis.t2 = vec3(b, s + n.y * n.y * a, -n.y);
  return basis;
}

// r(d) and its gradient on the unit sphere (a tangent vector, world units per radian).
struct SurfaceSample {
  float radius;
  vec3 radiusGradient;
};

// M x for the rows of M = diag(1/radii) axes^T.
SPEC_FN vec3 toUnitFrame(SolverParams p, vec3 x) {
  return vec3(dot(vec3(p.toUnit0), x), dot(vec3(p.toUnit1), x), dot(vec3(p.toUnit2), x));
}

SPEC_FN vec3 fromUnitFrameTransposed(SolverParams p, vec3 y) {
  return vec3(p.toUnit0) * y.x + vec3(p.toUnit1) * y.y + vec3(p.toUnit2) * y.z;
}

SPEC_FN SurfaceSample evaluateSurface(SolverParams p, vec3 d SPEC_REFLECTOR_PARAM) {
  SurfaceSample s;
  uint kind = p.kinds.y;
  if (kind == SPEC_REFLECTOR_SPHERE) {
    s.radius = p.shape.w;
    s.radiusGradient = vec3(0.0f);
  } else if (kind == SPEC_REFLECTOR_ELLIPSOID) {
    // The ray O + t d meets |M (x - c)| = 1 at the positive root (O is inside).
    vec3 o = toUnitFrame(p, vec3(p.origin) - vec3(p.shape));
    vec3 m = toUnitFrame(p, d);
    float a = dot(m, m);
    float b = dot(o, m);
    float c = dot(o, o) - 1.0f;
    float root = sqrt(max(b * b - a * c, 0.0f));
    float t = b >= 0.0f ? -c / (b + root) : (root - b) / a;  // the stable form of each sign
    vec3 normal = fromUnitFrameTransposed(p, o + t * m);     // grad of |M (x - c)|^2 / 2
    float normalDotD = dot(normal, d);
    s.radius = t;
    // Implicit differentiation of F(O + r(d) d) = 0.
    s.radiusGradient = -t * (normal - normalDotD * d) / normalDotD;
  } else {
    vec4 texel = sampleReflectorCube(d SPEC_REFLECTOR_ARG);
    vec3 gradient = vec3(texel.y, texel.z, texel.w);
    s.radius = texel.x;
    s.radiusGradient = gradient - dot(gradient, d) * d;  // interpolation leaves the tangent plane
  }
  return s;
}

// The reflecting side's unit normal at P(d), from r and grad r alone:
// n is parallel to d - grad r / r for any star-shaped surface.
SPEC_FN vec3 mirrorNormal(SolverParams p, vec3 d, SurfaceSample s) {
  vec3 outward = safeNormalize(d - s.radiusGradient / s.radius);
  return p.kinds.z == SPEC_MIRROR_INSIDE ? -outward : outward;
}

// One point of the reflector with the optical path through it.
struct PathSample {
  vec3 direction;  // d, unit
  vec3 point;      // P(d)
  vec3 gradient;   // of |EP| + |PV| with respect to d: a tangent vector at d
  float pathLength;
  float radius;    // r(d)
  float facing;    // the smaller cosine between the mirror normal and the ways to E and V
};

SPEC_FN PathSample samplePath(SolverParams p, vec3 vertex, vec3 d SPEC_REFLECTOR_PARAM) {
  SurfaceSample s = evaluateSurface(p, d SPEC_REFLECTOR_ARG);
  PathSample path;
  path.direction = d;
  path.point = vec3(p.origin) + s.radius * d;
  vec3 toEye = vec3(p.eye) - path.point;
  vec3 toVertex = vertex - path.point;
  float eyeLength = length(toEye);
  float vertexLength = length(toVertex);
  path.pathLength = eyeLength + vertexLength;
  path.radius = s.radius;
  vec3 towardsEye = eyeLength > 1.0e-30f ? toEye / eyeLength : vec3(0.0f);
  vec3 towardsVertex = vertexLength > 1.0e-30f ? toVertex / vertexLength : vec3(0.0f);
  vec3 normal = mirrorNormal(p, d, s);
  path.facing = min(dot(towardsEye, normal), dot(towardsVertex, normal));
  // dl/dP = -(unit towards E + unit towards V); dP = (grad r . dd) d + r dd.
  vec3 e = -(towardsEye + towardsVertex);
  float eAlongD = dot(e, d);
  path.gradient = eAlongD * s.radiusGradient + s.radius * (e - eAlongD * d);
  return path;
}

// An upper bound, in pixels, on how far the image of P moves when P moves from
// a to b: the move as if it were square to the line of sight. Measuring the
// plain projected distance instead would let a grazing solve stop while P is
// still far off along the line of sight, on the wrong side of the silhouette.
SPEC_FN float pixelDistance(SolverParams p, vec3 a, vec3 b) {
  return p.eye.w * length(b - a) / max(length(a - vec3(p.eye)), 1.0e-30f);
}

SPEC_SHARED_END

#endif

#pragma once
// Exact reflection points in double precision, the yardstick of the solver's
// tests and benchmark. Independent of the solver's code and of its start.
#include <glm/glm.hpp>

#include "reflection/shape/reflector_surface.h"

namespace spec::reflection {

struct ExactReflection {
  bool visible = false;  // a reflection exists and both E and V see P from the mirror's side
  glm::dvec3 point{0.0};
};

// Sphere, E and V outside: the point lies on the great arc between the
// directions of E and V from the centre (Ofek); bisection on the derivative of
// the path length along that arc, which changes sign once.
ExactReflection exactSphereReflection(const glm::dvec3& center, double radius, const glm::dvec3& eye,
                                      const glm::dvec3& vertex);

// Ellipsoid, E and V outside: exact Newton iteration (analytic Riemannian
// Hessian) with a line search on the path length over P = c + A diag(r) u,
// |u| = 1, from three starts (the projections of E, V and their middle); the
// visible stationary point of smallest path length.
ExactReflection exactEllipsoidReflection(const Ellipsoid& ellipsoid, const glm::dvec3& eye,
                                         const glm::dvec3& vertex);

}  // namespace spec::reflection

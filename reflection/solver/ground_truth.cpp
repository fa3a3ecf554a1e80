#include "reflection/solver/ground_truth.h"

#include <cmath>

namespace spec::reflection {
namespace {

bool facing(const glm::dvec3& point, const glm::dvec3& normal, const glm::dvec3& eye, const glm::dvec3& vertex) {
  return glm::dot(eye - point, normal) > 0.0 && glm::dot(vertex - point, normal) > 0.0;
}

// Any unit vector perpendicular to the unit vector n.
glm::dvec3 perpendicular(const glm::dvec3& n) {
  const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(n, helper));
}

struct Stationary {
  bool converged = false;
  glm::dvec3 u{0.0};
  double pathLength = 0.0;
};

// Newton on the unit sphere of u for l(u) = |c + L u - E| + |c + L u - V|.
Stationary minimisePathOnEllipsoid(const glm::dvec3& c, const glm::dmat3& L, const glm::dvec3& eye,
                                   const glm::dvec3& vertex, glm::dvec3 u) {
  auto pathLength = [&](const glm::dvec3& x) {
    const glm::dvec3 p = c + L * x;
    return glm::length(p - eye) + glm::length(p - vertex);
  };
  Stationary result;
  double length = pathLength(u);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const glm::dvec3 p = c + L * u;
    const glm::dvec3 toE = p - eye, toV = p - vertex;
    const double dE = glm::length(toE), dV = glm::length(toV);
    const glm::dvec3 a = toE / dE, b = toV / dV;
    const glm::dvec3 euclideanGradient = glm::transpose(L) * (a + b);
    const glm::dmat3 curvature = (glm::dmat3(1.0) - glm::outerProduct(a, a)) / dE +
                                 (glm::dmat3(1.0) - glm::outerProduct(b, b)) / dV;
    const glm::dmat3 euclideanHessian = glm::transpose(L) * curvature * L;
    const glm::dvec3 t1 = perpendicular(u), t2 = glm::cross(u, t1);
    const double radial = glm::dot(euclideanGradient, u);
    const glm::dvec2 g(glm::dot(euclideanGradient, t1), glm::dot(euclideanGradient, t2));
    double hxx = glm::dot(t1, euclideanHessian * t1) - radial;
    double hyy = glm::dot(t2, euclideanHessian * t2) - radial;
    const double hxy = glm::dot(t1, euclideanHessian * t2);
    // Keep the step a descent direction far from the minimum.
    const double mean = 0.5 * (hxx + hyy);
    const double smallest = mean - std::sqrt(0.25 * (hxx - hyy) * (hxx - hyy) + hxy * hxy);
    const double shift = std::max(0.0, 1e-9 - smallest);
    hxx += shift;
    hyy += shift;
    const double det = hxx * hyy - hxy * hxy;
    glm::dvec2 step(-(hyy * g.x - hxy * g.y) / det, -(hxx * g.y - hxy * g.x) / det);
    if (glm::length(step) > 0.5) step *= 0.5 / glm::length(step);
    double t = 1.0;
    glm::dvec3 next = u;
    double nextLength = length;
    for (int k = 0; k < 60; ++k) {
      next = glm::normalize(u + t * (step.x * t1 + step.y * t2));
      nextLength = pathLength(next);
      if (nextLength <= length) break;
      t *= 0.5;
    }
    const double moved = glm::length(next - u);
    u = next;
    length = nextLength;
    if (moved < 1e-13) {
      result.converged = true;
      break;
    }
  }
  result.u = u;
  result.pathLength = length;
  return result;
}

}  // namespace

ExactReflection exactSphereReflection(const glm::dvec3& center, double radius, const glm::dvec3& eye,
                                      const glm::dvec3& vertex) {
  ExactReflection result;
  if (glm::length(eye - center) <= radius || glm::length(vertex - center) <= radius) return result;
  const glm::dvec3 u = glm::normalize(eye - center);
  const glm::dvec3 v = glm::normalize(vertex - center);
  const double sine = glm::length(glm::cross(u, v));
  const double cosine = glm::dot(u, v);
  glm::dvec3 point;
  if (sine < 1e-14) {
    if (cosine < 0.0) return result;  // V straight behind the sphere
    point = center + radius * u;
  } else {
    const glm::dvec3 w = glm::normalize(v - cosine * u);
    const double arc = std::atan2(sine, cosine);
    auto at = [&](double theta) { return center + radius * (std::cos(theta) * u + std::sin(theta) * w); };
    // dl/dtheta <= 0 at the projection of E and >= 0 at that of V.
    auto slope = [&](double theta) {
      const glm::dvec3 p = at(theta);
      const glm::dvec3 tangent = radius * (-std::sin(theta) * u + std::cos(theta) * w);
      return glm::dot(glm::normalize(p - eye) + glm::normalize(p - vertex), tangent);
    };
    double lo = 0.0, hi = arc;
    for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
      const double mid = 0.5 * (lo + hi);
      (slope(mid) < 0.0 ? lo : hi) = mid;
    }
    point = at(0.5 * (lo + hi));
  }
  result.point = point;
  result.visible = facing(point, (point - center) / radius, eye, vertex);
  return result;
}

ExactReflection exactEllipsoidReflection(const Ellipsoid& ellipsoid, const glm::dvec3& eye,
                                         const glm::dvec3& vertex) {
  ExactReflection result;
  const glm::dvec3 c(ellipsoid.center);
  const glm::dmat3 axes(ellipsoid.axes);
  const glm::dvec3 radii(ellipsoid.radii);
  const glm::dmat3 L = axes * glm::dmat3(radii.x, 0, 0, 0, radii.y, 0, 0, 0, radii.z);
  const glm::dmat3 toUnit = glm::inverse(L);
  const glm::dvec3 uE = toUnit * (eye - c), uV = toUnit * (vertex - c);
  if (glm::length(uE) <= 1.0 || glm::length(uV) <= 1.0) return result;
  const glm::dvec3 starts[3] = {glm::normalize(glm::normalize(uE) + glm::normalize(uV)), glm::normalize(uE),
                                glm::normalize(uV)};
  double best = INFINITY;
  for (const glm::dvec3& start : starts) {
    if (!std::isfinite(start.x)) continue;
    const Stationary s = minimisePathOnEllipsoid(c, L, eye, vertex, start);
    if (!s.converged || s.pathLength >= best) continue;
    const glm::dvec3 point = c + L * s.u;
    const glm::dvec3 normal = glm::normalize(glm::transpose(toUnit) * s.u);
    if (!facing(point, normal, eye, vertex)) continue;
    best = s.pathLength;
    result.visible = true;
    result.point = point;
  }
  return result;
}

}  // namespace spec::reflection

// A concave mirror's second reflection (shared/solver_second.h), on the CPU
// twin: on the inside of a sphere every stationary point of the path length
// lies on the great circle through the directions of E and V, so a dense
// search along that circle in double precision finds them all, the yardstick
// here.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/shared_solver.h"

namespace spec::testing {
namespace {

// The bowl of the passes' image tests: the lower half of a sphere of radius
// 1.5 about (0, 1.5, 0), the eye above it, about a 512-pixel image of 60 degrees.
const glm::vec3 kCentre(0.0f, 1.5f, 0.0f);
constexpr float kRadius = 1.5f;
const glm::vec3 kEye(0.0f, 2.55f, 0.95f);
constexpr float kPixelsPerRadian = 470.0f;
// The solver accepts a P beyond the rim's plane by its visibility slack
// (tolerance over pixels per radian, times the distances): under a millimetre here.
constexpr double kRimSlack = 1e-3;

gpu_shared::SolverParams bowlParams(reflection::MirrorSide side = reflection::MirrorSide::Inside) {
  reflection::Ellipsoid sphere;
  sphere.center = kCentre;
  sphere.radii = glm::vec3(kRadius);
  auto model = reflection::analyticReflector(sphere, kCentre, side);
  model.clip = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  return reflection::makeSolverParams(model, reflection::SolverView{kEye, kPixelsPerRadian},
                                      reflection::SolverOptions{}, 1);
}

// Every stationary point of |EP| + |PV| on the bowl (within the rim's slack),
// by sign changes of the derivative along the great circle, bisected.
std::vector<glm::dvec3> stationaryPoints(const glm::vec3& vertex) {
  const glm::dvec3 o(kCentre), e = glm::dvec3(kEye) - o, v = glm::dvec3(vertex) - o;
  const glm::dvec3 u = glm::normalize(e);
  const glm::dvec3 w = glm::normalize(glm::normalize(v) - glm::dot(glm::normalize(v), u) * u);
  const auto point = [&](double t) { return double(kRadius) * (std::cos(t) * u + std::sin(t) * w); };
  const auto length = [&](double t) { return glm::length(point(t) - e) + glm::length(point(t) - v); };
  const auto slope = [&](double t) { return length(t + 1e-7) - length(t - 1e-7); };
  const int n = 6000;
  std::vector<glm::dvec3> points;
  for (int k = 0; k < n; ++k) {
    double a = 2.0 * M_PI * k / n, b = 2.0 * M_PI * (k + 1) / n;
    if ((slope(a) < 0.0) == (slope(b) < 0.0)) continue;
    for (int i = 0; i < 50; ++i) {
      const double m = 0.5 * (a + b);
      ((slope(a) < 0.0) == (slope(m) < 0.0) ? a : b) = m;
    }
    if (point(a).y <= kRimSlack) points.push_back(o + point(a));
  }
  return points;
}

double pixels(const glm::dvec3& a, const glm::dvec3& b) {
  return kPixelsPerRadian * glm::length(a - b) / glm::length(a - glm::dvec3(kEye));
}

bool found(const gpu_shared::SolverResult& r) {
  return r.status == SPEC_SOLVER_CONVERGED || r.status == SPEC_SOLVER_UNSTABLE;
}

glm::dvec3 point(const gpu_shared::SolverResult& r) { return glm::dvec3(glm::vec3(r.pointLength)); }

// The true stationary point within a pixel of r's, or -1.
int matching(const std::vector<glm::dvec3>& truth, const gpu_shared::SolverResult& r) {
  for (size_t k = 0; k < truth.size(); ++k)
    if (pixels(truth[k], point(r)) < 1.0) return int(k);
  return -1;
}

struct Solved {
  glm::vec3 vertex;
  std::vector<glm::dvec3> truth;
  gpu_shared::SolverResult first, second;
};

// Random vertices in the bowl, below its rim, with both answers and the truth.
std::vector<Solved> solveBowlCloud() {
  const gpu_shared::SolverParams params = bowlParams();
  std::mt19937 random(7);
  std::uniform_real_distribution<float> offset(-1.0f, 1.0f);
  std::vector<Solved> cloud;
  for (int i = 0; i < 3000; ++i) {
    const glm::vec3 v = kCentre + 1.4f * glm::vec3(offset(random), -std::abs(offset(random)), offset(random));
    if (glm::length(v - kCentre) > 1.45f) continue;
    Solved s{v, stationaryPoints(v), reflection::solveVertexOnCpu(params, v), {}};
    s.second = reflection::solveSecondVertexOnCpu(params, v, s.first);
    cloud.push_back(s);
  }
  return cloud;
}

const std::vector<Solved>& bowlCloud() {
  static const std::vector<Solved> cloud = solveBowlCloud();
  return cloud;
}

TEST(SecondReflection, FindsTheOtherStationaryPointOfTheBowl) {
  size_t several = 0, bothFound = 0;
  for (const Solved& s : bowlCloud()) {
    if (s.truth.size() < 2) continue;
    ++several;
    const int a = found(s.first) ? matching(s.truth, s.first) : -1;
    const int b = found(s.second) ? matching(s.truth, s.second) : -1;
    bothFound += a >= 0 && b >= 0 && a != b ? 1 : 0;
  }
  // Measured 902 of 905 (2026-12-15): the misses are two reflections a few
  // pixels apart at a caustic. Without the second solve: none.
  EXPECT_GT(several, 600u);
  EXPECT_GE(double(bothFound), 0.98 * double(several));
}

TEST(SecondReflection, TheFirstIsNeverFoundTwice) {
  const double tolerance = double(bowlParams().origin.w);
  for (const Solved& s : bowlCloud()) {
    if (!found(s.second)) continue;
    EXPECT_GT(pixels(point(s.first), point(s.second)), 2.0 * tolerance)
        << "vertex " << s.vertex.x << "," << s.vertex.y << "," << s.vertex.z;
  }
}

TEST(SecondReflection, EverySecondIsATrueReflectionOnTheBowl) {
  size_t seconds = 0;
  for (const Solved& s : bowlCloud()) {
    if (!found(s.second)) {
      EXPECT_EQ(s.second.status, SPEC_SOLVER_NO_REFLECTION);
      continue;
    }
    ++seconds;
    EXPECT_GE(matching(s.truth, s.second), 0) << "vertex " << s.vertex.x << "," << s.vertex.y << "," << s.vertex.z;
  }
  EXPECT_GT(seconds, 1000u);
}

// The near ball of the bowl scene: each of its vertices has two reflections,
// the second a saddle of the path length (eigenvalues about -0.5 and 0.9).
TEST(SecondReflection, ASecondImageIsASaddleThatReflects) {
  const gpu_shared::SolverParams params = bowlParams();
  for (const glm::vec3 v : {glm::vec3(0.35f, 0.18f, -0.1f), glm::vec3(0.55f, 0.38f, -0.1f), glm::vec3(0.35f, 0.38f, 0.1f)}) {
    const gpu_shared::SolverResult first = reflection::solveVertexOnCpu(params, v);
    const gpu_shared::SolverResult second = reflection::solveSecondVertexOnCpu(params, v, first);
    ASSERT_EQ(first.status, SPEC_SOLVER_CONVERGED);
    ASSERT_EQ(second.status, SPEC_SOLVER_CONVERGED);
    const std::vector<glm::dvec3> truth = stationaryPoints(v);
    ASSERT_EQ(truth.size(), 2u);
    EXPECT_NE(matching(truth, first), matching(truth, second));
    // Solved from there by the one-reflection rule, it is a saddle: unstable.
    const glm::vec3 start = glm::normalize(glm::vec3(second.pointLength) - kCentre);
    const gpu_shared::SolverResult again = gpu_shared::solveVertexFrom(params, v, start, nullptr);
    EXPECT_EQ(again.status, SPEC_SOLVER_UNSTABLE);
    EXPECT_LT(pixels(point(again), point(second)), 1.0);
  }
}

// Inside a closed ellipsoid the stationary points leave the great circle the
// starts are taken on: every second found still obeys the law of reflection
// and differs from the first.
TEST(SecondReflection, OnAnEllipsoidEverySecondObeysTheLawOfReflection) {
  reflection::Ellipsoid e;
  e.radii = glm::vec3(1.0f, 0.8f, 1.2f);
  const glm::vec3 eye(0.2f, 0.1f, 0.5f);
  const auto params = reflection::makeSolverParams(
      reflection::analyticReflector(e, glm::vec3(0.05f, 0.0f, 0.0f), reflection::MirrorSide::Inside),
      reflection::SolverView{eye, 600.0f}, reflection::SolverOptions{}, 1);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> offset(-0.7f, 0.7f);
  size_t seconds = 0;
  double worstLaw = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 v(offset(random), offset(random), offset(random));
    const gpu_shared::SolverResult first = reflection::solveVertexOnCpu(params, v);
    const gpu_shared::SolverResult second = reflection::solveSecondVertexOnCpu(params, v, first);
    if (second.status != SPEC_SOLVER_CONVERGED) continue;
    ++seconds;
    // The normal of |M x| = 1 at P against the bisector of the ways to E and V.
    const glm::dvec3 p = point(second);
    const glm::dvec3 normal = glm::normalize(p / glm::dvec3(e.radii * e.radii));
    const glm::dvec3 bisector =
        glm::normalize(glm::normalize(glm::dvec3(eye) - p) + glm::normalize(glm::dvec3(v) - p));
    worstLaw = std::max(worstLaw, glm::length(glm::cross(bisector, normal)));
    if (found(first)) {
      EXPECT_GT(glm::length(point(first) - p), 1e-3);
    }
  }
  EXPECT_GT(seconds, 500u);
  EXPECT_LT(worstLaw, 1e-3);
}

TEST(SecondReflection, AVertexOutsideOrAtTheCentreOrInvalid) {
  const gpu_shared::SolverParams params = bowlParams();
  const glm::vec3 outside(0.0f, -0.2f, 0.0f);  // under the bowl
  const gpu_shared::SolverResult first = reflection::solveVertexOnCpu(params, outside);
  EXPECT_EQ(reflection::solveSecondVertexOnCpu(params, outside, first).status, SPEC_SOLVER_INSIDE);
  // A vertex at O of a concave ellipsoid: found on a circle through E and the first.
  reflection::Ellipsoid e;
  e.radii = glm::vec3(1.0f, 0.8f, 1.2f);
  const auto ellipsoid = reflection::makeSolverParams(
      reflection::analyticReflector(e, glm::vec3(0.0f), reflection::MirrorSide::Inside),
      reflection::SolverView{glm::vec3(0.2f, 0.1f, 0.5f), 600.0f}, reflection::SolverOptions{}, 1);
  const glm::vec3 atO(0.0f);
  const gpu_shared::SolverResult second =
      reflection::solveSecondVertexOnCpu(ellipsoid, atO, reflection::solveVertexOnCpu(ellipsoid, atO));
  EXPECT_EQ(second.status, SPEC_SOLVER_CONVERGED);
  EXPECT_TRUE(std::isfinite(second.pointLength.x + second.pointLength.y + second.pointLength.z));
  const glm::vec3 nan(NAN, 0.5f, 0.0f);
  EXPECT_EQ(reflection::solveSecondVertexOnCpu(params, nan, reflection::solveVertexOnCpu(params, nan)).status,
            SPEC_SOLVER_INVALID_INPUT);
}

TEST(SecondReflection, OnlyOnAConcaveAnalyticMirror) {
  const gpu_shared::SolverParams convex = bowlParams(reflection::MirrorSide::Outside);
  EXPECT_THROW(reflection::solveSecondVertexOnCpu(convex, kEye, gpu_shared::SolverResult{}), Error);
}

}  // namespace
}  // namespace spec::testing

// Accuracy of both solvers against the exact reflection on random vertex
// clouds around a sphere and an ellipsoid (eye at distance 4, 512x512, 45
// degree field of view). The bounds come from measurement (see the report in
// the closing note); run with SPECULAR_SOLVER_CLOUD_SIZE=1000000 for the
// full-size figures.
#include <cstdio>

#include <gtest/gtest.h>

#include "reflection/solver/cpu_solver.h"
#include "tests/reflection/solver/vertex_clouds.h"

namespace spec::testing {
namespace {

using reflection::SolverKind;

struct Case {
  reflection::ReflectorModel model;
  ExactSolver exact;
  std::vector<glm::vec4> cloud;
};

Case sphereCase() {
  reflection::Ellipsoid sphere;
  Case c{reflection::analyticReflector(sphere, sphere.center), {}, shellCloud(sphere, cloudSize(20000), 1.05f, 3.0f, 7)};
  c.exact = [](const glm::dvec3& v) {
    return reflection::exactSphereReflection(glm::dvec3(0.0), 1.0, glm::dvec3(measurementCamera().eye), v);
  };
  return c;
}

Case ellipsoidCase() {
  const reflection::Ellipsoid e = tiltedEllipsoid();
  Case c{reflection::analyticReflector(e, e.center), {}, shellCloud(e, cloudSize(20000), 1.05f, 3.0f, 11)};
  c.exact = [e](const glm::dvec3& v) {
    return reflection::exactEllipsoidReflection(e, glm::dvec3(measurementCamera().eye), v);
  };
  return c;
}

AccuracyReport run(const Case& c, SolverKind kind, uint32_t maxIterations, const std::string& name) {
  const auto results = solveCloud(c.model, c.cloud, kind, measurementCamera(), maxIterations);
  const AccuracyReport report = compareWithExact(c.cloud, results, c.exact);
  std::printf("%s\n", report.summary(name).c_str());
  return report;
}

// Measured on 1M vertices (SPECULAR_SOLVER_CLOUD_SIZE=1000000): robust 7.4e-5
// of visible sphere vertices and 2.0e-5 of ellipsoid ones more than 1 px off,
// all of them seen within 0.02 degrees of grazing incidence (the reflection
// sits on the silhouette); p99 error 0.0001 / 0.0005 px.
TEST(SolverAccuracy, RobustOnSphere) {
  const AccuracyReport r = run(sphereCase(), SolverKind::Robust, 24, "robust sphere");
  EXPECT_GT(r.visible, r.vertices * 7 / 10);
  EXPECT_LT(r.shareOverOnePixel(), 1e-4);
  EXPECT_EQ(r.spurious, 0u);
  EXPECT_LT(r.p99ErrorPx, 0.01);
  EXPECT_LT(r.meanIterations, 3.5);
}

TEST(SolverAccuracy, RobustOnEllipsoid) {
  const AccuracyReport r = run(ellipsoidCase(), SolverKind::Robust, 24, "robust ellipsoid");
  EXPECT_GT(r.visible, r.vertices / 2);
  EXPECT_LT(r.shareOverOnePixel(), 2e-4);
  EXPECT_EQ(r.spurious, 0u);
  EXPECT_LT(r.p99ErrorPx, 0.01);
  EXPECT_LT(r.meanIterations, 4.5);
}

// The paper's method is kept faithful for comparison; measured on 1M vertices
// (32 iterations): 1.24% of visible sphere vertices and 6.1% of ellipsoid ones
// more than 1 px off, nearly all of them not converged (the triangle collapses
// into a sliver along the arc and the backtracking cannot rebuild it in time).
TEST(SolverAccuracy, Rh06OnSphere) {
  const AccuracyReport r = run(sphereCase(), SolverKind::Rh06, 32, "rh06 sphere");
  EXPECT_GT(r.visible, r.vertices * 7 / 10);
  EXPECT_LT(r.shareOverOnePixel(), 0.03);
}

TEST(SolverAccuracy, Rh06OnEllipsoid) {
  const AccuracyReport r = run(ellipsoidCase(), SolverKind::Rh06, 32, "rh06 ellipsoid");
  EXPECT_GT(r.visible, r.vertices / 2);
  EXPECT_LT(r.shareOverOnePixel(), 0.10);
}

}  // namespace
}  // namespace spec::testing

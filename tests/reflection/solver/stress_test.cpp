// Stress cases of issue 4, each its own test, for both solvers: vertices
// touching the reflector, grazing incidence, an eye almost on the surface, V on
// the line through E and O, scales from 1e-4 to 1e4, non-finite input, and
// termination within the iteration limit.
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "reflection/solver/cpu_solver.h"
#include "tests/reflection/solver/vertex_clouds.h"

namespace spec::testing {
namespace {

using reflection::SolverKind;
constexpr SolverKind kKinds[] = {SolverKind::Robust, SolverKind::Rh06};

reflection::ReflectorModel unitSphere() {
  return reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
}

ExactSolver exactUnitSphere(const scene::Camera& camera) {
  return [eye = glm::dvec3(camera.eye)](const glm::dvec3& v) {
    return reflection::exactSphereReflection(glm::dvec3(0.0), 1.0, eye, v);
  };
}

bool finiteResult(const gpu_shared::SolverResult& r) {
  return std::isfinite(r.pointLength.x) && std::isfinite(r.pointLength.y) && std::isfinite(r.pointLength.z) &&
         std::isfinite(r.pointLength.w);
}

TEST(SolverStress, VerticesTouchingTheReflector) {
  // V at heights from 1e-7 (the touching shortcut) to 1e-3 above the sphere, facing the eye.
  std::vector<glm::vec4> cloud;
  for (float height : {1e-7f, 1e-5f, 1e-4f, 1e-3f}) {
    for (const glm::vec4& p : shellCloud(reflection::Ellipsoid{}, 500, 1.0f, 1.0f, 3)) {
      if (p.z > 0.3f) cloud.emplace_back(glm::vec3(p) * (1.0f + height), 1.0f);
    }
  }
  for (SolverKind kind : kKinds) {
    const auto results = solveCloud(unitSphere(), cloud, kind);
    const AccuracyReport r = compareWithExact(cloud, results, exactUnitSphere(measurementCamera()));
    std::printf("%s\n", r.summary(std::string("touching, ") + reflection::solverKindName(kind)).c_str());
    EXPECT_EQ(r.visible, cloud.size());
    // The paper's triangle collapses badly onto the kink of |PV| (measured: 63%
    // of these more than 1 px off); it is only required to stay finite there.
    if (kind == SolverKind::Robust) {
      EXPECT_EQ(r.overOnePixel, 0u);
    }
    for (size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_TRUE(finiteResult(results[i]));
      if (results[i].status != SPEC_SOLVER_CONVERGED) continue;
      EXPECT_NEAR(results[i].pointLength.w, glm::length(glm::vec3(cloud[i]) - glm::vec3(results[i].pointLength)),
                  1e-5f);
    }
  }
}

TEST(SolverStress, GrazingAnglesNearTheSilhouette) {
  // Vertices whose exact reflection is seen at 80 to 89.9 degrees of incidence.
  const scene::Camera camera = measurementCamera();
  const ExactSolver exact = exactUnitSphere(camera);
  std::vector<glm::vec4> cloud;
  for (const glm::vec4& v : shellCloud(reflection::Ellipsoid{}, 100000, 1.05f, 3.0f, 5)) {
    const reflection::ExactReflection t = exact(glm::dvec3(glm::vec3(v)));
    if (!t.visible) continue;
    const double cosine = glm::dot(glm::normalize(glm::dvec3(camera.eye) - t.point), glm::normalize(t.point));
    if (cosine > 0.0017 && cosine < 0.17) cloud.push_back(v);
  }
  ASSERT_GT(cloud.size(), 5000u);
  for (SolverKind kind : kKinds) {
    const AccuracyReport r = compareWithExact(cloud, solveCloud(unitSphere(), cloud, kind), exact);
    std::printf("%s\n", r.summary(std::string("grazing, ") + reflection::solverKindName(kind)).c_str());
    EXPECT_LT(r.shareOverOnePixel(), kind == SolverKind::Robust ? 1e-3 : 0.15);
  }
}

TEST(SolverStress, EyeVeryCloseToTheReflector) {
  for (float gap : {1e-3f, 1e-2f}) {
    scene::Camera camera = measurementCamera();
    camera.eye = glm::vec3(0.0f, 0.0f, 1.0f + gap);
    camera.znear = gap * 0.1f;
    const auto cloud = shellCloud(reflection::Ellipsoid{}, 20000, 1.05f, 3.0f, 13);
    const AccuracyReport r =
        compareWithExact(cloud, solveCloud(unitSphere(), cloud, SolverKind::Robust, camera), exactUnitSphere(camera), camera);
    std::printf("%s\n", r.summary("eye gap " + std::to_string(gap)).c_str());
    EXPECT_GT(r.visible, 100u);
    EXPECT_EQ(r.overOnePixel, 0u);
    EXPECT_EQ(r.spurious, 0u);
  }
}

TEST(SolverStress, VertexOnTheLineFromTheEyeThroughTheCentre) {
  const std::vector<glm::vec4> cloud = {{0.0f, 0.0f, 2.0f, 1.0f},   // between E and the sphere
                                        {0.0f, 0.0f, 8.0f, 1.0f},   // behind the eye
                                        {0.0f, 0.0f, -2.0f, 1.0f},  // hidden straight behind the sphere
                                        {1e-6f, 0.0f, 2.0f, 1.0f}};  // almost on the line
  for (SolverKind kind : kKinds) {
    const auto results = solveCloud(unitSphere(), cloud, kind);
    for (size_t i : {0u, 1u, 3u}) {
      EXPECT_EQ(results[i].status, SPEC_SOLVER_CONVERGED) << reflection::solverKindName(kind) << " vertex " << i;
      EXPECT_NEAR(results[i].pointLength.z, 1.0f, 1e-4f);
      EXPECT_NEAR(results[i].pointLength.x, 0.0f, 1e-4f);
    }
    EXPECT_EQ(results[2].status, SPEC_SOLVER_NO_REFLECTION) << reflection::solverKindName(kind);
    for (const auto& r : results) EXPECT_TRUE(finiteResult(r));
  }
}

TEST(SolverStress, ScalesFromTenThousandthsToTenThousands) {
  for (float scale : {1e-4f, 1e-2f, 1e2f, 1e4f}) {
    reflection::Ellipsoid sphere;
    sphere.radii = glm::vec3(scale);
    const auto model = reflection::analyticReflector(sphere, glm::vec3(0.0f));
    scene::Camera camera = measurementCamera();
    camera.eye *= scale;
    camera.znear *= scale;
    camera.zfar *= scale;
    const auto cloud = shellCloud(sphere, 5000, 1.05f, 3.0f, 17);
    const ExactSolver exact = [&](const glm::dvec3& v) {
      return reflection::exactSphereReflection(glm::dvec3(0.0), double(scale), glm::dvec3(camera.eye), v);
    };
    const AccuracyReport r = compareWithExact(cloud, solveCloud(model, cloud, SolverKind::Robust, camera), exact, camera);
    std::printf("%s\n", r.summary("scale " + std::to_string(scale)).c_str());
    EXPECT_LT(r.shareOverOnePixel(), 1e-3);
  }
  // Unit sphere, vertices from 1e-4 above the surface out to 1e4 away.
  std::vector<glm::vec4> cloud;
  for (float distance : {1.0001f, 1.001f, 10.0f, 100.0f, 1e3f, 1e4f}) {
    for (const glm::vec4& p : shellCloud(reflection::Ellipsoid{}, 1000, 1.0f, 1.0f, 19))
      cloud.emplace_back(glm::vec3(p) * distance, 1.0f);
  }
  const AccuracyReport r =
      compareWithExact(cloud, solveCloud(unitSphere(), cloud, SolverKind::Robust), exactUnitSphere(measurementCamera()));
  std::printf("%s\n", r.summary("distances 1e-4 to 1e4").c_str());
  EXPECT_GT(r.visible, cloud.size() / 2);
  // Measured 6 of 4744, all 1e-4 above the surface at grazing incidence.
  EXPECT_LT(r.shareOverOnePixel(), 2e-3);
}

TEST(SolverStress, NonFiniteAndHugeInputsAreInvalid) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec4> cloud = {{nan, 0.0f, 2.0f, 1.0f}, {0.0f, inf, 2.0f, 1.0f}, {-inf, 0.0f, 0.0f, 1.0f},
                                        {1e30f, 1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, nan, 1.0f}};
  for (SolverKind kind : kKinds) {
    for (const auto& r : solveCloud(unitSphere(), cloud, kind)) {
      EXPECT_EQ(r.status, SPEC_SOLVER_INVALID_INPUT);
      EXPECT_TRUE(finiteResult(r));
    }
  }
}

TEST(SolverStress, EveryVertexTerminatesWithinTheLimitAndNoNaNLeaves) {
  // A cloud that also reaches inside the sphere and far away.
  const auto cloud = shellCloud(reflection::Ellipsoid{}, 20000, 0.0f, 6.0f, 23);
  for (SolverKind kind : kKinds) {
    for (uint32_t limit : {1u, 3u, 24u}) {
      const auto results = solveCloud(unitSphere(), cloud, kind, measurementCamera(), limit);
      size_t inside = 0;
      for (size_t i = 0; i < cloud.size(); ++i) {
        ASSERT_LE(results[i].iterations, limit);
        ASSERT_TRUE(finiteResult(results[i]));
        ASSERT_LT(results[i].status, SPEC_SOLVER_STATUS_COUNT);
        const bool vertexInside = glm::length(glm::vec3(cloud[i])) < 1.0f;
        if (results[i].status == SPEC_SOLVER_INSIDE) inside++;
        EXPECT_EQ(results[i].status == SPEC_SOLVER_INSIDE, vertexInside) << "vertex " << i;
      }
      EXPECT_GT(inside, 0u);
    }
  }
}

TEST(SolverStress, EyeInsideAConvexReflectorSeesNothing) {
  scene::Camera camera = measurementCamera();
  camera.eye = glm::vec3(0.0f, 0.0f, 0.5f);
  const auto cloud = shellCloud(reflection::Ellipsoid{}, 1000, 1.05f, 3.0f, 29);
  for (const auto& r : solveCloud(unitSphere(), cloud, SolverKind::Robust, camera))
    EXPECT_EQ(r.status, SPEC_SOLVER_NO_REFLECTION);
}

}  // namespace
}  // namespace spec::testing

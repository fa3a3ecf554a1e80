// Numerical stress of the solver far from the world origin (hardening issue,
// item 8): a unit mirror sphere, its eye and its vertices all translated by
// 1e4 to 1e7, and inputs whose path length leaves float's range. The solver
// works relative to the reflector's centre O, so its precision follows the
// sphere's size, not the distance to the origin.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/solver/cpu_solver.h"
#include "tests/reflection/solver/vertex_clouds.h"

namespace spec::testing {
namespace {

using reflection::SolverKind;

// The float spacing of numbers of magnitude `x` (one unit in the last place).
double floatSpacing(double x) {
  const float f = float(std::abs(x));
  return double(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

struct FarSolve {
  size_t visible = 0;    // the exact reflection (of the float inputs) is visible
  size_t converged = 0;  // of those, converged
  double maxErrorSpacings = 0.0;  // |P - exact| in float spacings at the sphere's distance from the origin
};

// A reflector moved by `offset`, with the measurement camera and a shell of
// vertices around it moved along.
struct MovedSetup {
  reflection::ReflectorModel model;
  scene::Camera camera;
  std::vector<glm::vec4> cloud;
};

MovedSetup moved(reflection::Ellipsoid shape, glm::vec3 offset, size_t count, float inner, float outer,
                 uint32_t seed) {
  MovedSetup setup;
  setup.camera = measurementCamera();
  setup.camera.eye += offset;
  setup.camera.target += offset;
  for (const glm::vec4& v : shellCloud(shape, count, inner, outer, seed))
    setup.cloud.emplace_back(glm::vec3(v) + offset, 1.0f);
  shape.center += offset;
  setup.model = reflection::analyticReflector(shape, shape.center);
  return setup;
}

// A unit sphere at `offset`; truth from the float inputs in double (what the solver was given).
FarSolve solveFarSphere(glm::vec3 offset, SolverKind kind, size_t count) {
  const MovedSetup setup = moved(reflection::Ellipsoid{}, offset, count, 1.05f, 3.0f, 31);
  const scene::Camera& camera = setup.camera;
  const std::vector<glm::vec4>& cloud = setup.cloud;
  const auto results = solveCloud(setup.model, cloud, kind, camera);
  const double spacing = floatSpacing(glm::length(offset) + 4.0);
  FarSolve report;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const reflection::ExactReflection truth = reflection::exactSphereReflection(
        glm::dvec3(offset), 1.0, glm::dvec3(camera.eye), glm::dvec3(glm::vec3(cloud[i])));
    if (!truth.visible) continue;
    // A reflection within a few float steps of the silhouette may be either.
    const glm::dvec3 normal = glm::normalize(truth.point - glm::dvec3(offset));
    if (glm::dot(normal, glm::normalize(glm::dvec3(camera.eye) - truth.point)) < 1e-3) continue;
    report.visible++;
    if (results[i].status != SPEC_SOLVER_CONVERGED) continue;
    report.converged++;
    const double error = glm::length(glm::dvec3(glm::vec3(results[i].pointLength)) - truth.point);
    report.maxErrorSpacings = std::max(report.maxErrorSpacings, error / spacing);
  }
  return report;
}

TEST(SolverFarFromOrigin, ConvergesAsAtTheOriginAndRobustHitsTheExactPoint) {
  // Before the solve moved to O's frame, at 1e5 P = O + r d rounded to 0.008,
  // a hundredth of the radius, and most of these ended max_iterations.
  for (SolverKind kind : {SolverKind::Robust, SolverKind::Rh06}) {
    const FarSolve atOrigin = solveFarSphere(glm::vec3(0.0f), kind, 2000);
    const double originShare = double(atOrigin.converged) / double(atOrigin.visible);
    for (float distance : {1e4f, 1e5f, 1e6f, 1e7f}) {
      const FarSolve r = solveFarSphere(glm::vec3(distance, -0.5f * distance, 0.25f * distance), kind, 2000);
      std::printf("%s at %g: %zu visible, %zu converged (%zu of %zu at the origin), max error %.2f float spacings\n",
                  reflection::solverKindName(kind), double(distance), r.visible, r.converged, atOrigin.converged,
                  atOrigin.visible, r.maxErrorSpacings);
      ASSERT_GT(r.visible, 1000u);
      EXPECT_GE(double(r.converged) / double(r.visible), originShare - 0.005) << double(distance);
      // The robust answer rounds to world floats once, when O is added back:
      // within a spacing, plus its own error (a small fraction of a pixel,
      // 1e-4 of the radius here). rh06's stop rule accepts answers a few
      // pixels off wherever the sphere is (stress_test.cpp), so only its
      // convergence is compared.
      if (kind == SolverKind::Robust) {
        EXPECT_LT(r.maxErrorSpacings, 2.0) << double(distance);
      }
    }
  }
}

TEST(SolverFarFromOrigin, EveryResultStaysFiniteOnAFarEllipsoid) {
  // A tilted ellipsoid 1e7 from the origin, vertices inside and around it.
  // Before, 1192 of the 4000 ended max_iterations (robust; rh06 253).
  for (SolverKind kind : {SolverKind::Robust, SolverKind::Rh06}) {
    const MovedSetup setup = moved(tiltedEllipsoid(), glm::vec3(-1e7f, 3e6f, 5e6f), 4000, 0.0f, 4.0f, 37);
    size_t statuses[SPEC_SOLVER_STATUS_COUNT] = {};
    for (const auto& r : solveCloud(setup.model, setup.cloud, kind, setup.camera)) {
      ASSERT_LT(r.status, SPEC_SOLVER_STATUS_COUNT);
      statuses[r.status]++;
      EXPECT_TRUE(std::isfinite(r.pointLength.x) && std::isfinite(r.pointLength.y) &&
                  std::isfinite(r.pointLength.z) && std::isfinite(r.pointLength.w))
          << reflection::solverKindName(kind) << " status " << r.status << " path " << r.pointLength.w;
    }
    std::printf("%s: converged %zu, max_iterations %zu, no_reflection %zu, inside %zu, invalid %zu\n",
                reflection::solverKindName(kind), statuses[0], statuses[1], statuses[2], statuses[3], statuses[4]);
    EXPECT_LT(statuses[SPEC_SOLVER_MAX_ITERATIONS], setup.cloud.size() / 50) << reflection::solverKindName(kind);
  }
}

TEST(SolverFarFromOrigin, HugeOrNonFiniteEyeIsInvalidInput) {
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  const std::vector<glm::vec4> cloud = {{0.0f, 2.0f, 2.0f, 1.0f}};
  for (float eyeZ : {1e30f, std::numeric_limits<float>::infinity()}) {
    gpu_shared::SolverParams params = reflection::makeSolverParams(
        model, reflection::solverView(measurementCamera(), kImageSize, kImageSize), {}, 1);
    params.eye.z = eyeZ;
    const auto r = reflection::solveOnCpu(params, cloud)[0];
    EXPECT_EQ(r.status, SPEC_SOLVER_INVALID_INPUT) << "eye z " << eyeZ;
    EXPECT_TRUE(std::isfinite(r.pointLength.x) && std::isfinite(r.pointLength.w));
  }
}

// A host asking for an eye the solver cannot take is told so before any
// solve, rather than getting invalid_input for every vertex (the solver
// fuzzer's far-eye finding: |E - O| overflowed to inf at 1.2e35).
TEST(SolverFarFromOrigin, AnEyeBeyondTheSolversRangeIsRefusedByTheHost) {
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  reflection::SolverView view = reflection::solverView(measurementCamera(), kImageSize, kImageSize);
  view.eye = glm::vec3(-1.2e35f, 0.0f, 0.0f);
  try {
    reflection::makeSolverParams(model, view, {}, 1);
    ADD_FAILURE() << "expected spec::Error for an eye at 1.2e35";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("camera: eye position beyond"), std::string::npos) << e.what();
  }
}

// Radii the solver's float arithmetic cannot square (the solver fuzzer's
// finding: a 1 x 1.3e38 x 1.1e20 ellipsoid gave a converged P at infinity).
TEST(SolverFarFromOrigin, EllipsoidRadiiBeyondTheSolversRangeAreRefused) {
  for (const glm::vec3 radii : {glm::vec3(1.0f, 1.3e38f, 1.1e20f), glm::vec3(1e-30f), glm::vec3(1.0f, 1.0f, 1e7f)}) {
    reflection::Ellipsoid shape;
    shape.radii = radii;
    try {
      reflection::analyticReflector(shape, glm::vec3(0.0f));
      ADD_FAILURE() << "expected spec::Error for radii " << radii.x << ", " << radii.y << ", " << radii.z;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("beyond the solver's float range"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace spec::testing

// The compute pass against its C++ twin on lavapipe, with validation on: the
// same statuses for at least 99.9% of the vertices and reflections within a
// hundredth of a pixel where both converged.
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/camera.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/gpu_solve.h"
#include "reflection/solver/reflector_cube_map.h"
#include "tests/reflection/solver/vertex_clouds.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

using reflection::SolverKind;

class SolverPassTest : public GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    pass_ = reflection::createSolverPass(ctx());
  }
  void TearDown() override {
    reflection::destroySolverPass(device(), pass_);
    GpuTest::TearDown();
  }

  // Solves on both sides and compares statuses and reflected positions.
  // `tolerancePx`: how far apart the two answers may be where both converged;
  // the triangle method amplifies rounding differences (fused multiply-adds on
  // the GPU) up to its own stop tolerance, the Newton iteration does not.
  void expectAgreement(const reflection::ReflectorModel& model, SolverKind kind, const std::vector<glm::vec4>& cloud,
                       double tolerancePx, const reflection::GpuReflectorCubeMap* cube = nullptr) {
    reflection::SolverOptions options;
    options.kind = kind;
    const scene::Camera camera = measurementCamera();
    const auto params = reflection::makeSolverParams(
        model, reflection::solverView(camera, kImageSize, kImageSize), options, uint32_t(cloud.size()));
    const auto cpu = reflection::solveOnCpu(params, cloud, model.cubeMap.get());
    const auto gpu = reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud, cube);
    ASSERT_EQ(gpu.results.size(), cloud.size());
    ASSERT_EQ(gpu.gpuMilliseconds.size(), 1u);
    EXPECT_GT(gpu.gpuMilliseconds[0], 0.0);
    size_t sameStatus = 0, compared = 0, far = 0;
    double worstPx = 0.0;
    for (size_t i = 0; i < cloud.size(); ++i) {
      if (cpu[i].status == gpu.results[i].status) sameStatus++;
      if (cpu[i].status != SPEC_SOLVER_CONVERGED || gpu.results[i].status != SPEC_SOLVER_CONVERGED) continue;
      glm::vec2 cpuPixel, gpuPixel;
      ASSERT_TRUE(scene::projectToPixel(camera, kImageSize, kImageSize, glm::vec3(cpu[i].pointLength), cpuPixel));
      ASSERT_TRUE(scene::projectToPixel(camera, kImageSize, kImageSize, glm::vec3(gpu.results[i].pointLength), gpuPixel));
      const float px = glm::length(cpuPixel - gpuPixel);
      worstPx = std::max(worstPx, double(px));
      if (px > tolerancePx) far++;
      compared++;
    }
    std::printf("%s: %zu of %zu statuses equal, %zu compared, %zu more than %.2f px apart, worst %.5f px, %.3f ms\n",
                reflection::solverKindName(kind), sameStatus, cloud.size(), compared, far, tolerancePx, worstPx,
                gpu.gpuMilliseconds[0]);
    EXPECT_GE(double(sameStatus), 0.999 * double(cloud.size()));
    EXPECT_GT(compared, cloud.size() / 2);
    EXPECT_LE(double(far), 0.001 * double(compared));
  }

  reflection::SolverPass pass_;
};

TEST_F(SolverPassTest, GpuAgreesWithCpuOnSphere) {
  const auto cloud = shellCloud(reflection::Ellipsoid{}, 20000, 0.9f, 3.0f, 31);
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  expectAgreement(model, SolverKind::Robust, cloud, 0.01);
  expectAgreement(model, SolverKind::Rh06, cloud, 0.25);
}

TEST_F(SolverPassTest, GpuAgreesWithCpuOnEllipsoid) {
  const reflection::Ellipsoid e = tiltedEllipsoid();
  const auto cloud = shellCloud(e, 20000, 1.05f, 3.0f, 37);
  expectAgreement(reflection::analyticReflector(e, e.center + glm::vec3(0.1f, 0.0f, 0.05f)), SolverKind::Robust, cloud, 0.01);
}

TEST_F(SolverPassTest, GpuAgreesWithCpuOnCubeMap) {
  const reflection::Ellipsoid e = tiltedEllipsoid();
  auto cube = std::make_shared<reflection::ReflectorCubeMap>(
      reflection::buildCubeMap(reflection::analyticReflector(e, e.center), 64));
  const auto model = reflection::cubeMapReflector(cube);
  reflection::GpuReflectorCubeMap gpuCube = reflection::uploadReflectorCubeMap(ctx(), commandPool(), *cube);
  const auto cloud = shellCloud(e, 10000, 1.05f, 3.0f, 41);
  expectAgreement(model, SolverKind::Robust, cloud, 0.05, &gpuCube);
  reflection::destroyReflectorCubeMap(device(), gpuCube);
}

// The inside of a unit sphere, seen from inside (see concave_test.cpp): the
// same statuses for 99% of the vertices, positions within 1e-4 where both
// converged; returns the CPU's count of `countedStatus`.
size_t expectConcaveAgreement(const gpu::Context& context, VkCommandPool pool, const reflection::SolverPass& pass,
                              const reflection::ReflectorModel& model, const glm::vec3& eye, uint32_t countedStatus) {
  const auto params =
      reflection::makeSolverParams(model, reflection::SolverView{eye, 600.0f}, reflection::SolverOptions{}, 5000);
  std::vector<glm::vec4> cloud;
  for (const glm::vec4& v : shellCloud(reflection::Ellipsoid{}, 5000, 0.0f, 0.95f, 53)) cloud.push_back(v);
  const auto cpu = reflection::solveOnCpu(params, cloud);
  const auto gpu = reflection::solveOnGpu(context, pool, pass, params, cloud);
  size_t sameStatus = 0, far = 0, counted = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (cpu[i].status == gpu.results[i].status) sameStatus++;
    if (cpu[i].status == countedStatus) counted++;
    if (cpu[i].status == SPEC_SOLVER_CONVERGED && gpu.results[i].status == SPEC_SOLVER_CONVERGED &&
        glm::length(glm::vec3(cpu[i].pointLength) - glm::vec3(gpu.results[i].pointLength)) > 1e-4f)
      far++;
  }
  EXPECT_GE(double(sameStatus), 0.99 * double(cloud.size()));
  EXPECT_LE(far, cloud.size() / 1000);
  return counted;
}

TEST_F(SolverPassTest, GpuAgreesWithCpuOnConcaveMirror) {
  const auto model =
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f), reflection::MirrorSide::Inside);
  EXPECT_GT(expectConcaveAgreement(ctx(), commandPool(), pass_, model, glm::vec3(-0.5f, -0.5f, 0.0f),
                                   SPEC_SOLVER_UNSTABLE),
            0u);
}

TEST_F(SolverPassTest, GpuAgreesWithCpuOnOpenBowl) {
  // The lower half of the sphere, E above it: the vertices seen only in the
  // missing half have no reflection on both sides.
  auto model =
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f), reflection::MirrorSide::Inside);
  model.clip = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  EXPECT_GT(expectConcaveAgreement(ctx(), commandPool(), pass_, model, glm::vec3(0.0f, 0.3f, 0.4f),
                                   SPEC_SOLVER_NO_REFLECTION),
            0u);
}

TEST_F(SolverPassTest, GpuAgreesWithCpuOnTheSecondImage) {
  // The open bowl above, each vertex's second reflection (shared/solver_second.h)
  // from the CPU's first: the compute pass's second-image variant and the twin.
  auto model =
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f), reflection::MirrorSide::Inside);
  model.clip = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  auto params = reflection::makeSolverParams(model, reflection::SolverView{glm::vec3(0.0f, 0.3f, 0.4f), 600.0f},
                                             reflection::SolverOptions{}, 5000);
  const auto cloud = shellCloud(reflection::Ellipsoid{}, 5000, 0.0f, 0.95f, 59);
  const auto first = reflection::solveOnCpu(params, cloud);
  std::vector<gpu_shared::SolverResult> cpu;
  for (size_t i = 0; i < cloud.size(); ++i)
    cpu.push_back(reflection::solveSecondVertexOnCpu(params, glm::vec3(cloud[i]), first[i]));
  params.flags |= SPEC_SOLVER_SECOND_IMAGE;
  const auto gpu = reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud, nullptr, 1, first);
  size_t sameStatus = 0, far = 0, seconds = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (cpu[i].status == gpu.results[i].status) sameStatus++;
    if (cpu[i].status != SPEC_SOLVER_CONVERGED || gpu.results[i].status != SPEC_SOLVER_CONVERGED) continue;
    ++seconds;
    if (glm::length(glm::vec3(cpu[i].pointLength) - glm::vec3(gpu.results[i].pointLength)) > 1e-4f) far++;
  }
  std::printf("second image: %zu of %zu statuses equal, %zu converged on both, %zu apart\n", sameStatus,
              cloud.size(), seconds, far);
  EXPECT_GE(double(sameStatus), 0.99 * double(cloud.size()));
  EXPECT_GT(seconds, cloud.size() / 10);  // measured 565: many vertices see the bowl once
  EXPECT_LE(far, seconds / 1000);
  // A convex mirror has no second-image variant.
  params.kinds.z = SPEC_MIRROR_OUTSIDE;
  EXPECT_THROW(reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud, nullptr, 1, first), Error);
}

TEST_F(SolverPassTest, GpuConvergesFarFromTheOriginAsTheCpuDoes) {
  // The shared solver works relative to O on the GPU too: a unit sphere 1e5
  // from the origin converges as at the origin (before: about 30% of the
  // visible vertices, on both sides).
  const glm::vec3 offset(1e5f, -5e4f, 2.5e4f);
  scene::Camera camera = measurementCamera();
  camera.eye += offset;
  camera.target += offset;
  std::vector<glm::vec4> cloud;
  for (const glm::vec4& v : shellCloud(reflection::Ellipsoid{}, 4000, 1.05f, 3.0f, 41))
    cloud.emplace_back(glm::vec3(v) + offset, 1.0f);
  reflection::Ellipsoid sphere;
  sphere.center = offset;
  const auto params = reflection::makeSolverParams(reflection::analyticReflector(sphere, offset),
                                                   reflection::solverView(camera, kImageSize, kImageSize),
                                                   reflection::SolverOptions{}, uint32_t(cloud.size()));
  const auto cpu = reflection::solveOnCpu(params, cloud);
  const auto gpu = reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud);
  size_t cpuConverged = 0, gpuConverged = 0, maxIterations = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    cpuConverged += cpu[i].status == SPEC_SOLVER_CONVERGED;
    gpuConverged += gpu.results[i].status == SPEC_SOLVER_CONVERGED;
    maxIterations += gpu.results[i].status == SPEC_SOLVER_MAX_ITERATIONS;
  }
  std::printf("1e5 from the origin: converged %zu on the CPU, %zu on the GPU, max_iterations %zu on the GPU\n",
              cpuConverged, gpuConverged, maxIterations);
  EXPECT_GT(gpuConverged, cloud.size() / 2);
  EXPECT_NEAR(double(gpuConverged), double(cpuConverged), 0.001 * double(cloud.size()));
  EXPECT_LE(maxIterations, cloud.size() / 1000);
}

TEST_F(SolverPassTest, NonFiniteVerticesAreInvalidOnTheGpu) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec4> cloud = {{nan, 0.0f, 2.0f, 1.0f}, {0.0f, 0.0f, 2.0f, 1.0f}};
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  const auto params = reflection::makeSolverParams(model, reflection::solverView(measurementCamera(), 64, 64),
                                                   reflection::SolverOptions{}, 2);
  const auto gpu = reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud);
  EXPECT_EQ(gpu.results[0].status, SPEC_SOLVER_INVALID_INPUT);
  EXPECT_EQ(gpu.results[1].status, SPEC_SOLVER_CONVERGED);
  EXPECT_NEAR(gpu.results[1].pointLength.z, 1.0f, 1e-5f);
  EXPECT_NEAR(gpu.results[1].pointLength.w, 1.0f, 1e-5f);
}

TEST_F(SolverPassTest, MismatchedBindingsAreRefused) {
  reflection::ReflectorCubeMap cube = reflection::buildCubeMap(
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f)), 4);
  const auto params = reflection::makeSolverParams(
      reflection::cubeMapReflector(std::make_shared<reflection::ReflectorCubeMap>(cube)),
      reflection::solverView(measurementCamera(), 64, 64), reflection::SolverOptions{}, 1);
  const std::vector<glm::vec4> cloud = {{0.0f, 0.0f, 2.0f, 1.0f}};
  EXPECT_THROW(reflection::solveOnGpu(ctx(), commandPool(), pass_, params, cloud, nullptr), spec::Error);
}

}  // namespace
}  // namespace spec::testing

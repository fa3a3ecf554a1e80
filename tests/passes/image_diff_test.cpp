// Exact reflections and the environment map against the Embree reference, on
// the scenes of passes_scenes.h, over the pixels where the reflector is the
// visible surface in both the raster and the reference (their silhouettes differ
// by the tessellation, which is not what is measured here).
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/image/png_io.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/passes/pixel_masks.h"
#include "tests/passes/reference_image.h"
#include "tests/passes/tolerances.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::passes_test {
namespace {

using reflection::ReflectionMethod;

class ReflectionImageTest : public spec::testing::GpuTest,
                            public ::testing::WithParamInterface<const char*> {};

TestScene sceneNamed(const std::string& name) {
  if (name == "contact") return contactScene();
  if (name == "close_objects") return closeObjectsScene();
  if (name == "hidden_back") return hiddenBackScene();
  if (name == "two_mirrors") return twoMirrorsScene();
  if (name == "teapot") return teapotScene();
  return bowlScene();
}

TEST_P(ReflectionImageTest, ExactMatchesReferenceAndBeatsEnvMap) {
  const Tolerances sizes = loadTolerances();
  const SceneTolerance tolerance = sceneTolerance(GetParam());
  const TestScene t = sceneNamed(GetParam());

  reflection::ReflectionRenderOptions options;
  options.width = options.height = sizes.size;
  options.reflectors = t.reflectors;
  options.method = ReflectionMethod::Exact;
  const reflection::ReflectionFrame exact =
      reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  options.method = ReflectionMethod::EnvMap;
  options.envMap.faceSize = sizes.envMapFaceSize;
  const reflection::ReflectionFrame envMap =
      reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);

  const reference::ReferenceResult expected = referenceImage(t, sizes.size);

  const image::Mask mask =
      both(exact.reflectorMask,
           reflection::reflectorMask(t.scene, expected.instanceIds, sizes.size, sizes.size));
  image::CompareOptions compare;
  compare.mask = &mask;
  const image::CompareResult exactError = image::compareImages(exact.image, expected.image, compare);
  const image::CompareResult envMapError =
      image::compareImages(envMap.image, expected.image, compare);
  std::printf("[%s] reflector pixels %llu\n  exact : %s\n  envmap: %s\n", GetParam(),
              (unsigned long long)count(mask), image::formatCompareText(exactError).c_str(),
              image::formatCompareText(envMapError).c_str());

  for (const reflection::ReflectorSolve& solve : exact.solves) {
    uint32_t statuses[SPEC_SOLVER_STATUS_COUNT] = {};
    for (const gpu_shared::SolverResult& r : solve.results) ++statuses[std::min(r.status, 5u)];
    std::printf("  solver statuses (converged, max it, none, inside, invalid, unstable):");
    for (uint32_t n : statuses) std::printf(" %u", n);
    std::printf("\n");
  }
  EXPECT_GE(double(count(mask)), tolerance.minReflectorPixels);
  EXPECT_LE(exactError.meanAbsError, tolerance.exactMeanAbsErrorMax);
  EXPECT_EQ(exactError.nonFinitePixels, 0u);
  if (tolerance.envMapOverExactMin > 0.0) {
    EXPECT_GE(envMapError.meanAbsError, tolerance.envMapOverExactMin * exactError.meanAbsError);
  }

  if (HasFailure()) {
    spec::testing::writeTestImage("actual_exact", exact.image);
    spec::testing::writeTestImage("actual_envmap", envMap.image);
    spec::testing::writeTestImage("expected", expected.image);
    const std::string prefix = (spec::testing::testOutputDir() /
                                (std::string(GetParam()) + ".")).string();
    image::writePng(prefix + "exact.png", exact.image);
    image::writePng(prefix + "envmap.png", envMap.image);
    image::writePng(prefix + "expected.png", expected.image);
    image::writePng(prefix + "diff_exact.png", image::makeDiffImage(exact.image, expected.image, compare));
    image::writePng(prefix + "diff_envmap.png",
                    image::makeDiffImage(envMap.image, expected.image, compare));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ReflectionImageTest,
                         ::testing::Values("contact", "close_objects", "teapot", "hidden_back",
                                           "bowl", "two_mirrors"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

}  // namespace
}  // namespace spec::passes_test

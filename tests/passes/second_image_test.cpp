// Several reflections on a concave analytic mirror (severalReflections,
// reflection/api/second_images.h): the bowl of passes_scenes.h shows its near
// ball twice, once near the ball and once, large, at the bottom right of the
// view, where one reflection per vertex leaves the bowl black. Against the
// Embree reference, over the pixels where the bowl is the visible surface.
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/image/png_io.h"
#include "reflection/solver/cpu_solver.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/passes/pixel_masks.h"
#include "tests/passes/reference_image.h"
#include "tests/passes/tolerances.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::passes_test {
namespace {

using SecondImageTest = spec::testing::GpuTest;

// The near ball's blue: blue well above red and green, and bright enough.
bool blue(const glm::vec4& c) { return c.b > 0.02f && c.b > 2.0f * c.r && c.b > 1.5f * c.g; }

// The pixels of `mask` in the bottom rows from `fromRow` on.
image::Mask bottomRows(const image::Mask& mask, uint32_t fromRow) {
  image::Mask m = mask;
  for (uint32_t y = 0; y < m.height; ++y)
    for (uint32_t x = 0; x < m.width; ++x)
      if (y < fromRow) m.at(x, y) = 0;
  return m;
}

// Shares of the bowl scene's vertices (those solved, not decided without
// iterating) with a second reflection and in the middle zone, on the CPU twin
// with the frame's parameters: printed for the record.
void printShares(const TestScene& t, uint32_t size) {
  const reflection::ReflectorSetup& bowl = t.reflectors.at(0);
  gpu_shared::SolverParams params = reflection::makeSolverParams(
      bowl.model, reflection::solverView(t.camera, size, size), reflection::SolverOptions{}, 1);
  params.flags |= SPEC_SOLVER_SADDLE_REFLECTS;  // as the frame's first solve with several reflections
  uint32_t solved = 0, seconds = 0, unstableFirst = 0, unstableSecond = 0;
  for (const scene::Instance& instance : t.scene.instances) {
    if (&instance == &t.scene.instances[bowl.surface.instance]) continue;
    for (const scene::Vertex& v : t.scene.meshes[instance.mesh].vertices) {
      const glm::vec3 world(instance.transform * glm::vec4(v.position, 1.0f));
      const gpu_shared::SolverResult first = reflection::solveVertexOnCpu(params, world);
      if (first.iterations == 0) continue;
      const gpu_shared::SolverResult second = reflection::solveSecondVertexOnCpu(params, world, first);
      ++solved;
      seconds += second.status == SPEC_SOLVER_CONVERGED;
      unstableFirst += first.status == SPEC_SOLVER_UNSTABLE;
      unstableSecond += second.status == SPEC_SOLVER_UNSTABLE;
    }
  }
  std::printf("  CPU twin: %u vertices solved, %u with a converged second reflection, unstable %u first, "
              "%u second\n",
              solved, seconds, unstableFirst, unstableSecond);
}

TEST_F(SecondImageTest, TheBowlShowsTheNearBallTwice) {
  const Tolerances sizes = loadTolerances();
  const SceneTolerance tolerance = sceneTolerance("bowl_several_reflections");
  const TestScene t = bowlScene();
  reflection::ReflectionRenderOptions options;
  options.width = options.height = sizes.size;
  options.reflectors = t.reflectors;
  options.severalReflections = true;
  const reflection::ReflectionFrame exact =
      reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);

  const reference::ReferenceResult expected = referenceImage(t, sizes.size);

  const image::Mask mask =
      both(exact.reflectorMask, reflection::reflectorMask(t.scene, expected.instanceIds, sizes.size, sizes.size));
  image::CompareOptions compare;
  compare.mask = &mask;
  const image::CompareResult error = image::compareImages(exact.image, expected.image, compare);

  // The second image: below the first (which ends above 0.8 of the height).
  const image::Mask bottom = bottomRows(mask, uint32_t(0.85f * float(sizes.size)));
  uint64_t referenceBlue = 0, bothBlue = 0;
  for (size_t i = 0; i < bottom.values.size(); ++i) {
    if (!bottom.values[i] || !blue(expected.image.pixels[i])) continue;
    ++referenceBlue;
    bothBlue += blue(exact.image.pixels[i]) ? 1 : 0;
  }
  const double covered = referenceBlue > 0 ? double(bothBlue) / double(referenceBlue) : 0.0;
  std::printf("[bowl, every reflection] reflector pixels %llu\n  exact: %s\n  second image: %llu blue pixels in "
              "the reference, %.3f of them blue here\n",
              (unsigned long long)count(mask), image::formatCompareText(error).c_str(),
              (unsigned long long)referenceBlue, covered);
  printShares(t, sizes.size);

  EXPECT_GE(double(count(mask)), tolerance.minReflectorPixels);
  EXPECT_LE(error.meanAbsError, tolerance.exactMeanAbsErrorMax);
  EXPECT_EQ(error.nonFinitePixels, 0u);
  EXPECT_GE(double(referenceBlue), passGuardBound("min_bowl_second_image_pixels"));
  EXPECT_GE(covered, passGuardBound("min_bowl_second_image_coverage"));
  if (HasFailure()) {
    const std::string prefix = (spec::testing::testOutputDir() / "bowl_several.").string();
    image::writePng(prefix + "exact.png", exact.image);
    image::writePng(prefix + "expected.png", expected.image);
    image::writePng(prefix + "diff.png", image::makeDiffImage(exact.image, expected.image, compare));
  }
}

// A frame where nothing moved reuses both images' solutions (temporal reuse,
// reflection/api/temporal_reuse.h): the same picture, its second image
// included, with no solve recorded.
TEST_F(SecondImageTest, AStaticFrameReusesBothImages) {
  const TestScene t = bowlScene();
  reflection::ReflectionRenderOptions options;
  options.width = options.height = 96;
  options.reflectors = t.reflectors;
  options.severalReflections = true;
  options.warmStart = true;
  options.reuseStaticSolutions = true;
  reflection::ReflectionRenderer renderer = reflection::createReflectionRenderer(ctx(), commandPool(), t.scene, options);
  const reflection::ReflectionFrame first = reflection::renderReflectionFrame(ctx(), commandPool(), renderer, t.camera);
  const reflection::ReflectionFrame again = reflection::renderReflectionFrame(ctx(), commandPool(), renderer, t.camera);
  reflection::destroyReflectionRenderer(device(), renderer);
  const auto solveTime = [](const reflection::ReflectionFrame& f) {
    for (const gpu::PassTime& pass : f.passTimes)
      if (pass.name == "solve") return pass.milliseconds;
    return -1.0;
  };
  std::printf("solve %.3f ms, then %.3f ms reused\n", solveTime(first), solveTime(again));
  EXPECT_LT(solveTime(again), 0.5 * solveTime(first));
  ASSERT_EQ(first.image.pixels.size(), again.image.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < first.image.pixels.size(); ++i) differing += first.image.pixels[i] != again.image.pixels[i];
  EXPECT_EQ(differing, 0u);
  size_t secondImage = 0;  // the near ball's second image, blue in the bottom rows
  for (uint32_t y = uint32_t(0.85f * float(again.image.height)); y < again.image.height; ++y)
    for (uint32_t x = 0; x < again.image.width; ++x) secondImage += blue(again.image.at(x, y)) ? 1 : 0;
  std::printf("second image: %zu blue pixels in the reused frame's bottom rows\n", secondImage);
  EXPECT_GT(secondImage, 50u);  // measured 131 at 96x96; none with one reflection per vertex
}

}  // namespace
}  // namespace spec::passes_test

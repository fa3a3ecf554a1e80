// The module's temporal reuse on the demo's path (lavapipe, validation on):
// warm start costs fewer iterations per vertex than the arc start and agrees
// with it within the tolerance; a frame where nothing moved records no solve.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "samples/demo/demo_renderer.h"
#include "tests/demo/demo_test_options.h"
#include "tests/support/gpu_test.h"

namespace spec::demo {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;

class DemoTemporalTest : public testing::GpuTest {
 protected:
  DemoOptions options(bool warmStart, bool reuse) const { return demoTestOptions(kWidth, kHeight, warmStart, reuse); }
};

// Per reflector, what the two runs' answers to the same vertices say.
struct Agreement {
  double coldIterations = 0.0;  // summed over vertices that converged in both runs
  double warmIterations = 0.0;
  uint64_t converged = 0;       // in both runs, seen in front of the camera
  uint64_t apart = 0;           // of those, more than kAgreePixels apart on screen
  uint64_t lostConvergence = 0;  // converged with the arc start, not with the warm one
  uint64_t vertices = 0;
};

constexpr float kAgreePixels = 0.5f;  // twice the solver's stopping tolerance of 0.25 px

void compare(const gpu_shared::SolverResult& x, const gpu_shared::SolverResult& y, const scene::Camera& camera,
             Agreement& a) {
  ++a.vertices;
  const bool cold = x.status == SPEC_SOLVER_CONVERGED, warm = y.status == SPEC_SOLVER_CONVERGED;
  a.lostConvergence += cold && !warm;
  glm::vec2 px, py;
  if (!cold || !warm || !scene::projectToPixel(camera, kWidth, kHeight, glm::vec3(x.pointLength), px) ||
      !scene::projectToPixel(camera, kWidth, kHeight, glm::vec3(y.pointLength), py))
    return;
  ++a.converged;
  a.coldIterations += x.iterations;
  a.warmIterations += y.iterations;
  a.apart += glm::distance(px, py) > kAgreePixels;
}

// Frames 101..107 of the demo, each solved from the arc start and, in a
// second renderer, warm started from its previous frame. Measured on lavapipe,
// 2026-12-15 (iterations per vertex converged in both, arc -> warm): kettle
// 2.98 -> 1.38, chrome sphere 1.07 -> 1.07 and concave mirror 1.01 -> 1.01
// (spheres keep the arc start, see temporal_reuse.cpp); none of those
// vertices ends more than 0.5 px apart, and none converges from the arc start
// only. The bounds, 0.1% apart and 0.01% converged from the arc start only,
// leave room for float noise, not for a start that finds another reflection
// (the teapot body, not convex, put 3.4% apart) nor for a warm start that
// loses one (without the retry from the arc start, 27 of the kettle's 139,202).
TEST_F(DemoTemporalTest, WarmStartTakesFewerIterationsAndAgreesWithTheArcStart) {
  constexpr uint32_t kFirst = 100, kFrames = 8;
  DemoRenderer cold(&ctx(), commandPool(), options(false, false));
  DemoRenderer warm(&ctx(), commandPool(), options(true, false));
  std::vector<Agreement> reflectors(3);
  for (uint32_t k = kFirst; k < kFirst + kFrames; ++k) {
    const DemoFrame a = cold.render(k);
    const DemoFrame b = warm.render(k);
    EXPECT_EQ(a.stats.warmStartedReflectors, 0u);
    if (k == kFirst) continue;  // nothing to start from yet
    EXPECT_GE(b.stats.warmStartedReflectors, 1u) << "frame " << k;
    const scene::Camera& camera = cold.demo().scene.cameras.at(0);
    ASSERT_EQ(a.solves.size(), reflectors.size());
    ASSERT_EQ(b.solves.size(), reflectors.size());
    for (size_t r = 0; r < reflectors.size(); ++r) {
      ASSERT_EQ(a.solves[r].results.size(), b.solves[r].results.size());
      for (size_t v = 0; v < a.solves[r].results.size(); ++v)
        compare(a.solves[r].results[v], b.solves[r].results[v], camera, reflectors[r]);
    }
  }
  const char* names[] = {"kettle", "chrome sphere", "concave mirror"};
  for (size_t r = 0; r < reflectors.size(); ++r) {
    const Agreement& a = reflectors[r];
    const double n = double(std::max<uint64_t>(a.converged, 1));
    std::printf("%s: iterations per vertex converged in both, arc start %.3f, warm start %.3f (%llu vertices); "
                "more than %.1f px apart %.3f%%; converged from the arc start only %.3f%% (%llu of %llu)\n",
                names[r], a.coldIterations / n, a.warmIterations / n, (unsigned long long)a.converged,
                kAgreePixels, 100.0 * double(a.apart) / n,
                100.0 * double(a.lostConvergence) / double(std::max<uint64_t>(a.vertices, 1)),
                (unsigned long long)a.lostConvergence, (unsigned long long)a.vertices);
    ASSERT_GT(a.converged, 10000u) << names[r];
    EXPECT_LE(a.warmIterations, a.coldIterations) << names[r];
    EXPECT_LE(double(a.apart), 0.001 * n) << names[r];
    EXPECT_LE(double(a.lostConvergence), 1.0e-4 * double(a.vertices)) << names[r];
  }
  EXPECT_LT(reflectors[0].warmIterations, 0.6 * reflectors[0].coldIterations) << "the kettle's warm start";
}

const gpu::PassTime* findPass(const DemoFrame& frame, const std::string& name) {
  for (const gpu::PassTime& pass : frame.passTimes)
    if (pass.name == name) return &pass;
  return nullptr;
}

// The game paused: frame 60 drawn twice. The second time nothing that affects
// a reflector moved, so every reflector reuses its solution (no transform or
// solver dispatch recorded) and the picture and answers are the same; the
// next frame moves and solves again. Without reuseStaticSolutions the repeat
// solves everything again.
TEST_F(DemoTemporalTest, AFrameWhereNothingMovedRecordsNoSolve) {
  for (bool reuse : {true, false}) {
    DemoRenderer renderer(&ctx(), commandPool(), options(true, reuse));
    const DemoFrame first = renderer.render(60);
    const DemoFrame again = renderer.render(60);
    const DemoFrame next = renderer.render(61);
    ASSERT_GE(first.stats.reflectorsOnScreen, 2u);
    EXPECT_EQ(first.stats.solvedReflectors, first.stats.reflectorsOnScreen);
    EXPECT_EQ(again.stats.reflectorsOnScreen, first.stats.reflectorsOnScreen);
    EXPECT_EQ(next.stats.solvedReflectors, next.stats.reflectorsOnScreen) << "frame 61 moved";
    EXPECT_EQ(next.stats.reusedReflectors, 0u);
    if (!reuse) {
      EXPECT_EQ(again.stats.solvedReflectors, again.stats.reflectorsOnScreen);
      continue;
    }
    EXPECT_EQ(again.stats.solvedReflectors, 0u) << "a static frame recorded a solve";
    EXPECT_EQ(again.stats.reusedReflectors, again.stats.reflectorsOnScreen);
    EXPECT_EQ(again.stats.solvedVertices, 0u);
    // The answers are compared bitwise (below); the picture within a handful
    // of pixels: the compaction and edge passes append the reflected
    // triangles with atomics, in an order that follows lavapipe's threads, and
    // one run of the suite in several drew a static frame differently.
    size_t differing = 0;
    for (size_t i = 0; i < first.image.pixels.size(); ++i)
      differing += glm::any(glm::greaterThan(glm::abs(again.image.pixels[i] - first.image.pixels[i]),
                                             glm::vec4(1.0f / 255.0f)))
                       ? 1
                       : 0;
    EXPECT_LE(differing, first.image.pixels.size() / 1000) << "pixels that changed on a static frame";
    ASSERT_EQ(again.solves.size(), first.solves.size());
    for (size_t r = 0; r < first.solves.size(); ++r) {
      ASSERT_EQ(again.solves[r].results.size(), first.solves[r].results.size());
      EXPECT_EQ(std::memcmp(again.solves[r].results.data(), first.solves[r].results.data(),
                            first.solves[r].results.size() * sizeof(gpu_shared::SolverResult)),
                0);
    }
    const gpu::PassTime* solved = findPass(first, "solve");
    const gpu::PassTime* reused = findPass(again, "solve");
    if (solved && reused)
      std::printf("GPU time between the module's start and solve timestamps: %.3f ms solving, %.3f ms reusing\n",
                  solved->milliseconds, reused->milliseconds);
  }
}

}  // namespace
}  // namespace spec::demo

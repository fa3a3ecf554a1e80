// Frames of the demo scene on lavapipe, with validation (synchronization
// included): every method renders, frame K rendered alone is frame K of a
// longer run, and the exact method's frames match the Embree reference of the
// same frames on the reflectors.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "samples/demo/demo_renderer.h"
#include "tests/support/gpu_test.h"

namespace spec::demo {
namespace {

class DemoFrameTest : public testing::GpuTest {
 protected:
  DemoOptions options(DemoMethod method, uint32_t width = 96, uint32_t height = 54) const {
    DemoOptions o;
    o.method = method;
    o.width = width;
    o.height = height;
    o.shadowResolution = 256;
    o.envMapFaceSize = 32;
    return o;
  }
};

uint64_t litPixels(const image::ImageRGBA& image) {
  uint64_t lit = 0;
  for (const glm::vec4& p : image.pixels) {
    EXPECT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
    lit += (p.r + p.g + p.b) > 0.01f ? 1 : 0;
  }
  return lit;
}

// Pixels where the frame's visible surface is one of the demo's reflectors.
image::Mask reflectorPixels(const DemoScene& demo, const std::vector<uint32_t>& ids, uint32_t w, uint32_t h) {
  image::Mask mask{w, h, std::vector<uint8_t>(ids.size(), 0)};
  for (size_t i = 0; i < ids.size(); ++i)
    for (uint32_t r : {demo.rig.kettleBody, demo.rig.chromeSphere, demo.rig.concaveMirror})
      if (ids[i] == r + 1) mask.values[i] = 1;
  return mask;
}

// `mask` less the pixels within `radius` of one outside it: the silhouettes
// (tessellated in the raster, exact or differently tessellated in the
// reference) and the edges of objects in front are left out.
image::Mask eroded(const image::Mask& mask, int radius) {
  image::Mask out = mask;
  const int w = int(mask.width), h = int(mask.height);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= w || v >= h || !mask.values[size_t(v) * w + u]) out.values[size_t(y) * w + x] = 0;
        }
  return out;
}

TEST_F(DemoFrameTest, EveryMethodRendersAFewFrames) {
  for (DemoMethod method : {DemoMethod::Exact, DemoMethod::EnvMap, DemoMethod::None, DemoMethod::Embree}) {
    DemoRenderer renderer(&ctx(), commandPool(), options(method));
    for (uint32_t k : {0u, 45u}) {
      const DemoFrame frame = renderer.render(k);
      ASSERT_EQ(frame.image.pixels.size(), size_t(96) * 54) << demoMethodName(method);
      EXPECT_GT(litPixels(frame.image), frame.image.pixels.size() / 2) << demoMethodName(method) << " frame " << k;
      const image::Mask mask = reflectorPixels(renderer.demo(), frame.instanceIds, 96, 54);
      uint64_t onReflectors = 0;
      for (uint8_t v : mask.values) onReflectors += v;
      EXPECT_GT(onReflectors, 50u) << demoMethodName(method) << " frame " << k << ": the kettle is in view";
      if (method == DemoMethod::Exact) {
        EXPECT_GE(frame.stats.reflectorsOnScreen, 1u);
      }
    }
  }
}

// A renderer kept across frames (moved by applyScenePose) draws frame K as a
// fresh renderer drawing frame K alone does: exactly, unless the exact method
// warm starts from the frames before, which agrees within the solver's
// tolerance (a vertex with several reflections on the kettle may take
// another one, see demo_temporal_test.cpp). Measured on lavapipe, 96x54,
// 2026-12-15, warm started: MAE 0.00024, 0.27% of the pixels over 2/255.
TEST_F(DemoFrameTest, FrameKAloneEqualsFrameKOfALongerRun) {
  constexpr uint32_t kFrame = 40;
  constexpr double kWarmShareBound = 0.01;
  for (DemoMethod method : {DemoMethod::Exact, DemoMethod::EnvMap, DemoMethod::None})
    for (bool warm : {false, true}) {
      if (warm && method != DemoMethod::Exact) continue;
      DemoOptions o = options(method);
      o.warmStart = warm;
      DemoRenderer longRun(&ctx(), commandPool(), o);
      DemoFrame last;
      for (uint32_t k = kFrame - 4; k <= kFrame; ++k) last = longRun.render(k);
      DemoRenderer alone(&ctx(), commandPool(), o);
      const DemoFrame single = alone.render(kFrame);
      const image::CompareResult diff = image::compareImages(single.image, last.image, {});
      EXPECT_EQ(single.instanceIds, last.instanceIds) << demoMethodName(method);
      if (warm) {
        std::printf("exact, warm started: frame %u alone vs after 4 frames: MAE %.6f, %.3f%% of pixels over 2/255\n",
                    kFrame, diff.meanAbsError, 100.0 * diff.shareOverThreshold);
        EXPECT_LE(diff.shareOverThreshold, kWarmShareBound);
        continue;
      }
      EXPECT_EQ(diff.maxError, 0.0) << demoMethodName(method) << ": frame " << kFrame << " differs at ("
                                    << diff.maxErrorX << ", " << diff.maxErrorY << ")";
    }
}

// The exact method against the Embree reference of the same frame, on the
// pixels where both see a reflector (less a 1 px border), tone mapped.
// Measured on lavapipe (llvmpipe, 256 bits), 160x90, 2026-12-15: MAE 0.0140,
// 0.0115 and 0.0198 for frames 0, 110 and 300 (the environment map: 0.106,
// 0.139, 0.081); each bound is 1.5x its measurement. What remains is the
// method's own error: reflected edges are chords between reflected vertices
// (paper 4.5) and reflected shadows come from shadow maps.
struct FrameBound {
  uint32_t frame;
  double maxMeanAbsError;
};

TEST_F(DemoFrameTest, ExactFramesMatchTheEmbreeReferenceOnTheReflectors) {
  const FrameBound kExactBounds[] = {{0, 0.021}, {110, 0.0175}, {300, 0.030}};
  DemoRenderer exact(&ctx(), commandPool(), options(DemoMethod::Exact, 160, 90));
  DemoRenderer reference(nullptr, VK_NULL_HANDLE, options(DemoMethod::Embree, 160, 90));
  DemoRenderer envmap(&ctx(), commandPool(), options(DemoMethod::EnvMap, 160, 90));
  for (const FrameBound& bound : kExactBounds) {
    const DemoFrame a = exact.render(bound.frame);
    const DemoFrame b = reference.render(bound.frame);
    image::Mask mask = reflectorPixels(exact.demo(), a.instanceIds, 160, 90);
    const image::Mask theirs = reflectorPixels(reference.demo(), b.instanceIds, 160, 90);
    for (size_t i = 0; i < mask.values.size(); ++i) mask.values[i] = mask.values[i] && theirs.values[i];
    mask = eroded(mask, 1);
    image::CompareOptions compare;
    compare.mask = &mask;
    const image::CompareResult error = image::compareImages(a.image, b.image, compare);
    const image::CompareResult envError = image::compareImages(envmap.render(bound.frame).image, b.image, compare);
    std::printf("frame %u, %llu reflector pixels: exact vs reference MAE %.5f RMSE %.5f; envmap MAE %.5f RMSE %.5f\n",
                bound.frame, (unsigned long long)error.pixelCount, error.meanAbsError, error.rmse,
                envError.meanAbsError, envError.rmse);
    EXPECT_GT(error.pixelCount, 200u);
    EXPECT_LE(error.meanAbsError, bound.maxMeanAbsError) << "frame " << bound.frame;
    EXPECT_LT(3.0 * error.meanAbsError, envError.meanAbsError) << "frame " << bound.frame;
  }
}

}  // namespace
}  // namespace spec::demo

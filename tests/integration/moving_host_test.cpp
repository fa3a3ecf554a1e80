// The integration host (samples/integration) on lavapipe: its own device,
// vertex layout, forward pass and RGBA16F / D32_SFLOAT targets, two frames in
// flight, the mirror and the objects moving over 60 frames, the reflection
// module recorded into every frame through the public API. Frames kept along
// the way are each compared, on the mirror, with the Embree reference of the
// same frame (movingScene(f) rebuilt), and the host's messenger must have seen
// no validation message, synchronization validation included, and no object
// left at vkDestroyDevice.
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "reflection/reference/reference_renderer.h"
#include "samples/integration/host_engine.h"
#include "samples/integration/moving_scene.h"
#include "tests/support/test_output.h"

namespace spec::integration {
namespace {

constexpr uint32_t kSize = 160;

// The kept frames and the bound on each one's mean error (tone-mapped, over
// the eroded mirror mask). Measured on lavapipe (llvmpipe, 256 bits), 160x160,
// 2026-12-15: MAE 0.000332, 0.000200, 0.000502, 0.000288 and 0.000873; each
// bound is about 1.5x its frame's measurement, for the +-1 px edge differences
// lavapipe shows between SIMD widths. What remains is the method's own error:
// reflected edges are chords between reflected vertices (paper 4.5) and the
// reflected shadows come from shadow maps, not shadow rays. Frame 59 was
// 0.00499 while the module's composite added the reflection twice where a
// back face of the mirror was rasterized before the front face in front of it
// (white streaks along the rim from about frame 48 on); the composite now
// draws the reflector's depth first and adds once per pixel.
struct KeptFrameBound {
  uint32_t frame;
  double maxMeanAbsError;
};
const KeptFrameBound kKept[] = {
    {0, 0.0005}, {15, 0.0003}, {30, 0.00075}, {45, 0.00045}, {59, 0.0013}};

image::ImageRGBA toImage(const KeptFrame& frame) {
  image::ImageRGBA out(frame.width, frame.height);
  out.pixels = frame.pixels;
  return out;
}

// Where the reference sees the mirror, eroded by 2 px so that the silhouette
// (a tessellated ellipsoid in the raster, the exact one in the reference) and the
// edges of objects in front of it are left out: what is compared is the
// reflection inside the mirror.
image::Mask mirrorMask(const reference::ReferenceResult& reference) {
  image::Mask mask{kSize, kSize, std::vector<uint8_t>(size_t(kSize) * kSize, 0)};
  const auto isMirror = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < int(kSize) && y < int(kSize) &&
           reference.instanceIds[size_t(y) * kSize + x] == kReflectorInstance + 1;
  };
  for (int y = 0; y < int(kSize); ++y)
    for (int x = 0; x < int(kSize); ++x) {
      bool inside = true;
      for (int dy = -2; dy <= 2 && inside; ++dy)
        for (int dx = -2; dx <= 2 && inside; ++dx) inside = isMirror(x + dx, y + dy);
      mask.at(x, y) = inside;
    }
  return mask;
}

reference::ReferenceResult referenceFrame(uint32_t frame) {
  const scene::Scene scene = movingScene(frame);
  reference::ReferenceOptions options;
  options.width = options.height = kSize;
  options.threads = 2;
  options.progress = false;
  options.instanceIds = true;
  return reference::renderReference(scene, scene.cameras.at(0), options);
}

HostRun run(bool reflections) {
  HostOptions options;
  options.width = options.height = kSize;
  options.frames = 60;
  options.framesInFlight = 2;
  for (const KeptFrameBound& kept : kKept) options.keep.push_back(kept.frame);
  options.reflections = reflections;
  options.validation = true;
  return runHost(options);
}

TEST(MovingHostTest, EveryKeptFrameMatchesTheReferenceOfThatFrame) {
  const HostRun host = run(true);
  for (const std::string& message : host.messages) ADD_FAILURE() << message;
  EXPECT_TRUE(host.messages.empty());
  // The host alone (its forward pass, no module): what the mirror would show
  // without reflections, to show the comparison sees the reflection.
  const HostRun plain = run(false);
  EXPECT_TRUE(plain.messages.empty());
  ASSERT_EQ(host.frames.size(), std::size(kKept));
  ASSERT_EQ(plain.frames.size(), std::size(kKept));

  for (size_t i = 0; i < std::size(kKept); ++i) {
    const uint32_t frame = kKept[i].frame;
    ASSERT_EQ(host.frames[i].frame, frame);
    const reference::ReferenceResult expected = referenceFrame(frame);
    const image::Mask mask = mirrorMask(expected);
    image::CompareOptions compare;
    compare.mask = &mask;
    const image::ImageRGBA actual = toImage(host.frames[i]);
    const image::CompareResult error = image::compareImages(actual, expected.image, compare);
    const image::CompareResult without =
        image::compareImages(toImage(plain.frames[i]), expected.image, compare);
    std::printf("frame %2u: mirror pixels %llu\n  host + module: %s\n  host alone   : %s\n",
                frame, (unsigned long long)error.pixelCount,
                image::formatCompareText(error).c_str(),
                image::formatCompareText(without).c_str());
    // Measured 1372 (frame 30, objects in front) to 1992 mirror pixels.
    EXPECT_GT(error.pixelCount, 1000u) << "frame " << frame;
    EXPECT_LE(error.meanAbsError, kKept[i].maxMeanAbsError) << "frame " << frame;
    EXPECT_EQ(error.nonFinitePixels, 0u) << "frame " << frame;
    // Without the module the mirror shows only its highlights: measured MAE
    // 0.22 to 0.26, about 45 to 1100 times the error with it.
    EXPECT_GE(without.meanAbsError, 10.0 * error.meanAbsError) << "frame " << frame;
    // SPECULAR_KEEP_IMAGES=1 keeps them from a passing run too, to look at.
    if (HasFailure() || std::getenv("SPECULAR_KEEP_IMAGES")) {
      spec::testing::writeTestImage("host_" + std::to_string(frame), actual);
      spec::testing::writeTestImage("expected_" + std::to_string(frame), expected.image);
    }
  }
}

}  // namespace
}  // namespace spec::integration

// The built-in scene's teapot, whose body has creases (the lid meets its
// ring, the neck meets the dome, the body its foot): a vertex whose
// reflection would fall on a crease has no stationary point on either side
// and its solve runs out of iterations. With every reflection (a patch per
// curvature class, bordered by the creases) such an answer ends the patch's
// reflection, so the edge pass cuts its triangles there instead of dropping
// them; patch 0 (the body) is solved again from its own candidates where
// its arc start ended on another patch; and a later patch's edge pass keeps
// its refined edges off its neighbours' reflections and probes the
// triangles whose vertices all reflect off a thin patch. Fewer holes (black
// where the reference shows the room) open beside the creases, and the
// foot's crease is drawn closer to the reference.
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/scene/builtin_scene.h"
#include "tests/api/api_test_host.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

// 15 degrees at 192 px: the teapot at the pixel size of the built-in
// camera's 40 degrees at 512 px, where the holes were measured.
constexpr uint32_t kSize = 192;

uint32_t bodyInstance(const scene::Scene& scene) {
  for (uint32_t i = 0; i < scene.instances.size(); ++i)
    if (scene.instances[i].name == "teapot body") return i;
  ADD_FAILURE() << "the built-in scene has no teapot body";
  return 0;
}

float brightest(const image::ImageRGBA& image, size_t pixel) {
  const glm::vec4& p = image.pixels[pixel];
  return std::max({p.r, p.g, p.b});
}

// The pixels of `mask` in the lowest quarter of its rows (the teapot's base
// and the foot's crease).
image::Mask lowestQuarter(const image::Mask& mask) {
  uint32_t top = mask.height, bottom = 0;
  for (uint32_t y = 0; y < mask.height; ++y)
    for (uint32_t x = 0; x < mask.width; ++x)
      if (mask.values[size_t(y) * mask.width + x]) top = std::min(top, y), bottom = std::max(bottom, y);
  image::Mask low = mask;
  const uint32_t from = bottom - (bottom - top) / 4;
  for (uint32_t y = 0; y < std::min(from, mask.height); ++y)
    for (uint32_t x = 0; x < mask.width; ++x) low.values[size_t(y) * mask.width + x] = 0;
  return low;
}

class ApiCreaseTest : public spec::testing::GpuTest {};

TEST_F(ApiCreaseTest, EveryReflectionLeavesFewHolesBesideTheCreases) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  scene::Camera camera = builtin.cameras.front();
  camera.yfovDegrees = 15.0f;
  const uint32_t body = bodyInstance(builtin);
  const reference::ReferenceResult expected = referenceOf(builtin, camera, kSize);
  uint32_t holes[2] = {0, 0};
  double error[2] = {0.0, 0.0}, base[2] = {0.0, 0.0};
  for (int all = 0; all < 2; ++all) {
    host::RenderHostOptions options;
    options.severalReflections = all == 1;
    TestHost host = createTestHost(ctx(), commandPool(), builtin, kSize, options);
    const Frame frame = renderFrame(ctx(), commandPool(), host, camera);
    const image::Mask mask = both(idMask(frame.instanceIds, body, kSize), idMask(expected.instanceIds, body, kSize));
    // A hole: black (the mirror's own colour, nothing reflected) where the
    // reference shows something lit.
    for (size_t i = 0; i < mask.values.size(); ++i)
      holes[all] += mask.values[i] && brightest(frame.image, i) < 0.01f && brightest(expected.image, i) > 0.1f;
    const image::CompareResult compared = compareOn(frame.image, expected.image, mask);
    error[all] = compared.meanAbsError;
    base[all] = compareOn(frame.image, expected.image, lowestQuarter(mask)).meanAbsError;
    std::printf("built-in teapot, %s: %u holes, mean %.5f over %llu pixels, %.5f over the base\n",
                all ? "every reflection" : "one reflection", holes[all], error[all],
                static_cast<unsigned long long>(compared.pixelCount), base[all]);
    destroyTestHost(device(), host);
  }
  // Measured on lavapipe at 192x192, every reflection: 712 holes, mean
  // 0.0245 with a patch's unconverged answers dropped; 575 and 0.0211 with
  // them ending the reflection; 531 and 0.0200 with patch 0 solved again from
  // its candidates where its arc start ended off the patch. Then, in a later
  // patch's edge pass: 505 holes, mean 0.0198, 0.0452 over the base with a
  // refined midpoint off the patch ending its reflection; 510, 0.0195 and
  // 0.0462 with the triangles whose vertices all reflect off the patch probed
  // at their edges' midpoints; 480, 0.0193 and 0.0453 with both (one
  // reflection per vertex: 625, 0.0273, 0.0467).
  EXPECT_LT(holes[1], 495u);
  EXPECT_LT(error[1], 0.0196);
  EXPECT_LT(base[1], 0.0458);
}

}  // namespace
}  // namespace spec::api_test

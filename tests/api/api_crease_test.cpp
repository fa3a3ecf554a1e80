// The built-in scene's teapot, whose body has creases (the lid meets its
// ring, the neck meets the dome, the body its foot): a vertex whose
// reflection would fall on a crease has no stationary point on either side
// and its solve runs out of iterations. With every reflection (a patch per
// curvature class, bordered by the creases) such an answer ends the patch's
// reflection, so the edge pass cuts its triangles there instead of dropping
// them; patch 0 (the body) is solved again from its own candidates where
// its arc start ended on another patch, and its edge pass solves to more
// iterations; and a later patch's edge pass keeps its refined edges off its
// neighbours' reflections, probes the triangles whose vertices all reflect
// off a thin patch and carries its cuts on past the last probe that
// reflects where its solves ran out of iterations. Fewer holes (black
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
// The built-in camera's own view.
constexpr uint32_t kBuiltinSize = 512;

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

// The pixels of `mask` in the band of its rows from fraction from / 8 to
// to / 8 of the way down from its highest row to its lowest.
image::Mask rowsOf(const image::Mask& mask, uint32_t from, uint32_t to) {
  uint32_t top = mask.height, bottom = 0;
  for (uint32_t y = 0; y < mask.height; ++y)
    for (uint32_t x = 0; x < mask.width; ++x)
      if (mask.values[size_t(y) * mask.width + x]) top = std::min(top, y), bottom = std::max(bottom, y);
  image::Mask rows = mask;
  const uint32_t first = bottom - (bottom - top) * (8 - from) / 8;
  const uint32_t end = to == 8 ? mask.height : top + (bottom - top) * to / 8;
  for (uint32_t y = 0; y < mask.height; ++y)
    if (y < first || y >= end)
      for (uint32_t x = 0; x < mask.width; ++x) rows.values[size_t(y) * mask.width + x] = 0;
  return rows;
}

// How a frame of the teapot's body compares with the reference.
struct BodyError {
  uint32_t holes = 0;     // black (the mirror's own colour, nothing reflected) where the
                          // reference shows something lit
  double mean = 0.0;      // mean absolute error
  double shoulder = 0.0;  // the same over the second eighth of the rows (the body's
                          // shoulder under the lid's ring)
  double base = 0.0;      // over the lowest quarter (the base and the foot's crease)
};

BodyError renderedBodyError(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                            const scene::Camera& camera, uint32_t size, bool severalReflections,
                            const reference::ReferenceResult& expected) {
  host::RenderHostOptions options;
  options.severalReflections = severalReflections;
  TestHost host = createTestHost(ctx, pool, scene, size, options);
  const Frame frame = renderFrame(ctx, pool, host, camera);
  const uint32_t body = bodyInstance(scene);
  const image::Mask mask = both(idMask(frame.instanceIds, body, size), idMask(expected.instanceIds, body, size));
  BodyError e;
  for (size_t i = 0; i < mask.values.size(); ++i)
    e.holes += mask.values[i] && brightest(frame.image, i) < 0.01f && brightest(expected.image, i) > 0.1f;
  const image::CompareResult compared = compareOn(frame.image, expected.image, mask);
  e.mean = compared.meanAbsError;
  e.shoulder = compareOn(frame.image, expected.image, rowsOf(mask, 1, 2)).meanAbsError;
  e.base = compareOn(frame.image, expected.image, rowsOf(mask, 6, 8)).meanAbsError;
  std::printf("built-in teapot at %ux%u, %s: %u holes, mean %.5f over %llu pixels, %.5f over the "
              "shoulder, %.5f over the base\n",
              size, size, severalReflections ? "every reflection" : "one reflection", e.holes, e.mean,
              static_cast<unsigned long long>(compared.pixelCount), e.shoulder, e.base);
  destroyTestHost(ctx.device, host);
  return e;
}

class ApiCreaseTest : public spec::testing::GpuTest {};

TEST_F(ApiCreaseTest, EveryReflectionLeavesFewHolesBesideTheCreases) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  scene::Camera camera = builtin.cameras.front();
  camera.yfovDegrees = 15.0f;
  const reference::ReferenceResult expected = referenceOf(builtin, camera, kSize);
  BodyError e[2];
  for (int all = 0; all < 2; ++all)
    e[all] = renderedBodyError(ctx(), commandPool(), builtin, camera, kSize, all == 1, expected);
  // Measured on lavapipe at 192x192, every reflection: 712 holes, mean
  // 0.0245 with a patch's unconverged answers dropped; 575 and 0.0211 with
  // them ending the reflection; 531 and 0.0200 with patch 0 solved again from
  // its candidates where its arc start ended off the patch. Then, in a later
  // patch's edge pass: 505 holes, mean 0.0198, 0.0452 over the base with a
  // refined midpoint off the patch ending its reflection; 510, 0.0195 and
  // 0.0462 with the triangles whose vertices all reflect off the patch probed
  // at their edges' midpoints; 480, 0.0193 and 0.0453 with both (one
  // reflection per vertex: 625, 0.0273, 0.0467). 430, 0.0180 and 0.0460,
  // 0.0271 over the shoulder, with a later patch's cut carried on past its
  // last probe that reflects where its solves ran out of iterations and
  // patch 0's edge pass solving to 24 iterations, not 8 (483, 0.0190 and
  // 0.0453 with neither; 0.0293 over the shoulder at 8 iterations; the base
  // a little worse with the cuts carried on). The numbers vary by about 0.5%
  // from run to run (the order of the edge pass's extra triangles is its
  // atomics').
  EXPECT_LT(e[1].holes, 445u);
  EXPECT_LT(e[1].mean, 0.0187);
  EXPECT_LT(e[1].shoulder, 0.0280);
  EXPECT_LT(e[1].base, 0.0476);
}

// The built-in view itself, where the holes were found (at the top of the
// body, where the lid, its ring and neck meet it), every reflection.
TEST_F(ApiCreaseTest, EveryReflectionFillsTheTopOfTheBodyAtTheBuiltInView) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  const scene::Camera& camera = builtin.cameras.front();
  const reference::ReferenceResult expected = referenceOf(builtin, camera, kBuiltinSize);
  const BodyError e = renderedBodyError(ctx(), commandPool(), builtin, camera, kBuiltinSize, true, expected);
  // Measured on lavapipe: 408 holes, mean 0.0180 to 0.0182 (457 and 0.0190
  // with a later patch's cuts not carried on).
  EXPECT_LT(e.holes, 422u);
  EXPECT_LT(e.mean, 0.0188);
}

}  // namespace
}  // namespace spec::api_test

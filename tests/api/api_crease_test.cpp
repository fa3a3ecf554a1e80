// The built-in scene's teapot, whose body has creases (the lid meets its
// ring, the neck meets the dome, the body its foot): a vertex whose
// reflection would fall on a crease has no stationary point on either side
// and its solve runs out of iterations. With every reflection (a patch per
// curvature class, bordered by the creases) such an answer ends the patch's
// reflection, so the edge pass cuts its triangles there instead of dropping
// them; patch 0 (the body) is solved again from its own candidates where
// its arc start ended on another patch; and a later patch's edge pass keeps
// its refined edges off its neighbours' reflections, probes the triangles
// whose vertices all reflect off a thin patch and carries its cuts on past
// the last probe that reflects where its solves ran out of iterations.
// Fewer holes (black where the reference shows the room) open beside the
// creases, and the foot's crease is drawn closer to the reference.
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

// How a frame of the teapot's body compares with the reference.
struct BodyError {
  uint32_t holes = 0;     // black (the mirror's own colour, nothing reflected) where the
                          // reference shows something lit
  double mean = 0.0;      // mean absolute error
  double base = 0.0;      // the same over the lowest quarter of the rows (the base and
                          // the foot's crease)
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
  e.base = compareOn(frame.image, expected.image, lowestQuarter(mask)).meanAbsError;
  std::printf("built-in teapot at %ux%u, %s: %u holes, mean %.5f over %llu pixels, %.5f over the base\n",
              size, size, severalReflections ? "every reflection" : "one reflection", e.holes, e.mean,
              static_cast<unsigned long long>(compared.pixelCount), e.base);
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
  // reflection per vertex: 625, 0.0273, 0.0467). 427 to 430, 0.0183 and
  // 0.0460 with a later patch's cut carried on past its last probe that
  // reflects where its solves ran out of iterations (the base a little
  // worse); 406 to 408, 0.0181 and 0.0459 with a later patch's cuts bisected
  // 4 times instead of 6 (the carried cut reaching 4 times as far).
  EXPECT_LT(e[1].holes, 425u);
  EXPECT_LT(e[1].mean, 0.0190);
  EXPECT_LT(e[1].base, 0.0476);
}

// The built-in view itself, where the holes were found (at the top of the
// body, where the lid, its ring and neck meet it), every reflection.
TEST_F(ApiCreaseTest, EveryReflectionFillsTheTopOfTheBodyAtTheBuiltInView) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  const scene::Camera& camera = builtin.cameras.front();
  const reference::ReferenceResult expected = referenceOf(builtin, camera, kBuiltinSize);
  const BodyError e = renderedBodyError(ctx(), commandPool(), builtin, camera, kBuiltinSize, true, expected);
  // Measured on lavapipe: 387 holes, mean 0.0181 (407 and 0.0183 with a
  // later patch's cuts bisected 6 times, 458 and 0.0193 with them not
  // carried on).
  EXPECT_LT(e.holes, 402u);
  EXPECT_LT(e.mean, 0.0190);
}

}  // namespace
}  // namespace spec::api_test

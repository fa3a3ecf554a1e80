// The built-in scene's teapot, whose body has creases (the lid meets its
// ring, the neck meets the dome, the body its foot): a vertex whose
// reflection would fall on a crease has no stationary point on either side
// and its solve runs out of iterations. With every reflection (a patch per
// curvature class, bordered by the creases) such an answer ends the patch's
// reflection, so the edge pass cuts its triangles there instead of dropping
// them; patch 0 (the body) is solved again from its own candidates where
// its arc start ended on another patch; and a later patch's edge pass cuts
// at the patch's border and probes the triangles whose vertices all reflect
// off a thin patch. Fewer holes (black where the reference shows the room)
// open beside the creases.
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

class ApiCreaseTest : public spec::testing::GpuTest {};

TEST_F(ApiCreaseTest, EveryReflectionLeavesFewHolesBesideTheCreases) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  scene::Camera camera = builtin.cameras.front();
  camera.yfovDegrees = 15.0f;
  const uint32_t body = bodyInstance(builtin);
  const reference::ReferenceResult expected = referenceOf(builtin, camera, kSize);
  uint32_t holes[2] = {0, 0};
  double error[2] = {0.0, 0.0};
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
    std::printf("built-in teapot, %s: %u holes, mean %.5f over %llu pixels\n",
                all ? "every reflection" : "one reflection", holes[all], error[all],
                static_cast<unsigned long long>(compared.pixelCount));
    destroyTestHost(device(), host);
  }
  // Measured on lavapipe at 192x192, every reflection: 712 holes, mean
  // 0.0245 with a patch's unconverged answers dropped; 575 and 0.0211 with
  // them ending the reflection; 531 and 0.0200 with patch 0 solved again from
  // its candidates where its arc start ended off the patch; then, in a later
  // patch's edge pass, 548 and 0.0194 with the probes off the patch ending
  // its reflection, 508 and 0.01945 with the triangles whose vertices all
  // reflect off it probed at their edges' midpoints, 525 and 0.0188 with both
  // (one reflection per vertex: 625, 0.0273).
  EXPECT_LT(holes[1], 540u);
  EXPECT_LT(error[1], 0.0192);
}

}  // namespace
}  // namespace spec::api_test

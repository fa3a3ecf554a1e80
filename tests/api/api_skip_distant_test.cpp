// SPECULAR_SKIP_DISTANT_BY_ENVMAP: instances far enough from a sphere mirror
// that an environment map from its centre shows them within a pixel are not
// solved but captured into the module's cube map, which is drawn again only
// when what it shows moved. Seen to skip (fewer vertices solved, captures
// counted) and to keep the picture within a pixel of the exact one.
#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "reflection/api/api_state.h"
#include "reflection/api/distant_envmap.h"
#include "samples/bench/bench_scenes.h"
#include "samples/host/reflection_frame.h"
#include "tests/api/api_test_host.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

using reflection::ReflectionFrame;
using reflection::ReflectionRenderer;

class SkipDistantTest : public GpuTest {
 protected:
  struct Run {
    ReflectionFrame frame;
    SpecularFrameStats stats{};
    uint32_t captures = 0;
  };

  Run render(const scene::Scene& s, uint32_t disabledRules, int frames = 1) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = 128;
    options.disabledSkipRules = disabledRules;
    ReflectionRenderer r = reflection::createReflectionRenderer(ctx(), commandPool(), s, options);
    Run run;
    for (int i = 0; i < frames; ++i)
      run.frame = reflection::renderReflectionFrame(ctx(), commandPool(), r, s.cameras.at(0));
    run.stats = r.exact.lastStats;
    run.captures = r.exact.context->slots.at(0).reflectors.at(0).distant.captures;
    reflection::destroyReflectionRenderer(device(), r);
    return run;
  }
};

// The radiance summed over the mask's pixels.
double radianceOn(const image::ImageRGBA& im, const image::Mask& mask) {
  double sum = 0.0;
  for (size_t i = 0; i < im.pixels.size(); ++i)
    if (mask.values[i]) sum += double(im.pixels[i].x) + im.pixels[i].y + im.pixels[i].z;
  return sum;
}

TEST(DistantBudget, TheSwitchDistanceFollowsThePixelBudget) {
  // A unit sphere 6 away, 830 px per radian (512x512 at 45 degrees, corners):
  // f R^2 / (4 (|EO| - R)) = 830 / 20 = 41.5 radii for 1 px, twice that for half.
  const glm::vec4 sphere(0.0f, 0.0f, 0.0f, 1.0f);
  const glm::vec3 eye(0.0f, 0.0f, 6.0f);
  const reflection::api::DistantBudget one = reflection::api::distantBudget(sphere, eye, 830.0f, 1.0f);
  const reflection::api::DistantBudget half = reflection::api::distantBudget(sphere, eye, 830.0f, 0.5f);
  EXPECT_NEAR(one.switchDistance, 41.5f * 1.01f, 0.01f);
  EXPECT_NEAR(half.switchDistance, 2.0f * one.switchDistance, 1e-3f);
  // 2 f / (1 + (|EO| - R) / R) = 1660 / 6, up to a multiple of 8.
  EXPECT_EQ(one.faceSize, 280u);
  // Nothing from inside the sphere.
  EXPECT_EQ(reflection::api::distantBudget(sphere, glm::vec3(0.2f), 830.0f, 1.0f).faceSize, 0u);
}

// A mirror sphere (radius 1) seen from 6 away with three balls beside it and
// eight large ones (radius 3) 20 to 30 radii away all round: at 128x128 the
// map serves what lies beyond about 10.5 radii, and those show a few pixels
// each in the mirror.
scene::Scene distantScene() {
  scene::Scene s = bench::makeScalingScene(3000, bench::CloudLayout::Around);
  const uint32_t big = scene::addMesh(s, scene::makeUvSphere(3.0f, 48, 24), "big");
  const glm::vec3 colors[] = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.8f, 0.2f}, {0.2f, 0.3f, 0.9f}, {0.9f, 0.9f, 0.2f}};
  for (int k = 0; k < 8; ++k) {
    const float a = 0.785f * float(k) + 0.3f;
    const glm::vec3 at = (20.0f + 1.3f * float(k)) * glm::normalize(glm::vec3(std::cos(a), 0.4f * std::sin(2.0f * a), std::sin(a)));
    const uint32_t paint = scene::addMaterial(s, "paint " + std::to_string(k), colors[k % 4], 0.0f, 0.5f);
    scene::addInstance(s, "far " + std::to_string(k), big, paint, scene::translation(at));
  }
  s.cameras.at(0).zfar = 60.0f;
  return s;
}

TEST_F(SkipDistantTest, DistantInstancesAreNotSolvedAndTheMapShowsThemWithinAPixel) {
  const scene::Scene s = distantScene();
  const Run on = render(s, 0);
  const Run off = render(s, SPECULAR_SKIP_DISTANT_BY_ENVMAP);
  EXPECT_LT(double(on.stats.solvedVertices), 0.6 * double(off.stats.solvedVertices))
      << on.stats.solvedVertices << " against " << off.stats.solvedVertices;
  EXPECT_EQ(on.captures, 1u);
  EXPECT_EQ(off.captures, 0u);
  // Over the mirror: the map moves the distant balls' images by a pixel at
  // most, and resamples them (a ball is a pixel or two there), so the
  // pictures differ on a few pixels at their edges...
  image::CompareOptions over;
  over.mask = &on.frame.reflectorMask;
  const image::CompareResult mirror = image::compareImages(on.frame.image, off.frame.image, over);
  ASSERT_GT(mirror.pixelCount, 1000u);
  EXPECT_LE(mirror.meanAbsError, 0.01);
  EXPECT_LE(mirror.shareOverThreshold, 0.05);
  // ...while the light they send to the mirror is all there (without the
  // map, a quarter of the mirror's is missing here)...
  const double onLight = radianceOn(on.frame.image, on.frame.reflectorMask);
  const double offLight = radianceOn(off.frame.image, on.frame.reflectorMask);
  EXPECT_NEAR(onLight, offLight, 0.05 * offLight);
  // ...and against the reference the map is hardly worse than solving them.
  const reference::ReferenceResult truth = api_test::referenceOf(s, s.cameras.at(0), 128);
  const double onError = image::compareImages(on.frame.image, truth.image, over).meanAbsError;
  const double offError = image::compareImages(off.frame.image, truth.image, over).meanAbsError;
  EXPECT_LE(onError, offError + 0.005) << onError << " against " << offError;
}

// Through a host that moves objects between frames (api_test_host.h): the
// map of a still background is captured once, a moved eye needs none (the
// map is seen from O), a moved distant ball does.
TEST_F(SkipDistantTest, TheMapIsCapturedAgainOnlyWhenADistantInstanceMoves) {
  const scene::Scene s = distantScene();
  api_test::TestHost host = api_test::createTestHost(ctx(), commandPool(), s, 128);
  auto captures = [&] { return host.host.context->slots.at(0).reflectors.at(0).distant.captures; };
  scene::Camera camera = s.cameras.at(0);
  api_test::renderFrame(ctx(), commandPool(), host, camera);
  EXPECT_EQ(captures(), 1u);
  api_test::renderFrame(ctx(), commandPool(), host, camera);
  EXPECT_EQ(captures(), 1u);
  camera.eye += glm::vec3(0.3f, 0.1f, 0.0f);
  api_test::renderFrame(ctx(), commandPool(), host, camera);
  EXPECT_EQ(captures(), 1u);
  const uint32_t far = uint32_t(s.instances.size()) - 1;
  api_test::moveInstance(ctx(), commandPool(), host, far,
                         scene::translation(glm::vec3(0.0f, 2.0f, 0.0f)) * s.instances[far].transform);
  const api_test::Frame moved = api_test::renderFrame(ctx(), commandPool(), host, camera);
  EXPECT_EQ(captures(), 2u);
  // The moved ball is where the reference puts it.
  const reference::ReferenceResult truth = api_test::referenceOf(host.scene, camera, 128);
  const image::Mask mirror =
      api_test::both(api_test::idMask(moved.instanceIds, 0, 128), api_test::idMask(truth.instanceIds, 0, 128));
  EXPECT_LE(api_test::compareOn(moved.image, truth.image, mirror).meanAbsError, 0.02);
  api_test::destroyTestHost(device(), host);
}

}  // namespace
}  // namespace spec::testing

// The module's own shadow pass (SpecularContextDesc::ownShadowMapSize) for a
// host that hands in no shadow maps: on the contact scene (a point light and
// a directional light; the sphere and the box shadow the floor the mirror
// reflects), the reflection lit with the module's own maps matches the
// Embree reference, and matches the picture lit with the host's maps where
// the unshadowed one does not. A module that ignored the option would draw
// the unshadowed picture.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kMirror = 1;  // contactScene's instances: floor, mirror, touching sphere, box
constexpr uint32_t kSphere = 2;

using Shadows = host::RenderHostOptions::Shadows;

class ApiOwnShadowsTest : public spec::testing::GpuTest {
 protected:
  Frame render(const passes_test::TestScene& t, Shadows shadows) {
    host::RenderHostOptions options;
    options.shadows = shadows;
    TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
    Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
    destroyTestHost(device(), host);
    return frame;
  }
};

TEST_F(ApiOwnShadowsTest, ModuleShadowsMatchTheReference) {
  const passes_test::TestScene t = passes_test::contactScene();
  const Frame own = render(t, Shadows::ModulePass);
  const Frame unshadowed = render(t, Shadows::None);
  const reference::ReferenceResult expected = referenceOf(t.scene, t.camera, kSize);
  const image::Mask mirror = both(idMask(own.instanceIds, kMirror, kSize),
                                  idMask(expected.instanceIds, kMirror, kSize));
  const image::CompareResult error = compareOn(own.image, expected.image, mirror);
  const image::CompareResult noShadows = compareOn(unshadowed.image, expected.image, mirror);
  std::printf("own shadows vs reference: mean %.5f over %llu px; unshadowed: mean %.5f\n",
              error.meanAbsError, static_cast<unsigned long long>(error.pixelCount),
              noShadows.meanAbsError);
  EXPECT_GT(error.pixelCount, 1000u);
  // The bound of ExactFrameMatchesTheReference (host maps) on the same frame.
  EXPECT_LT(error.meanAbsError, 0.005);
  EXPECT_LT(error.meanAbsError, 0.25 * noShadows.meanAbsError);  // measured 0.0033 vs 0.031
}

TEST_F(ApiOwnShadowsTest, ModuleShadowsMatchTheHostsShadowMaps) {
  const passes_test::TestScene t = passes_test::contactScene();
  const Frame own = render(t, Shadows::ModulePass);
  const Frame hostMaps = render(t, Shadows::HostMaps);
  const Frame unshadowed = render(t, Shadows::None);
  const image::Mask mirror = idMask(hostMaps.instanceIds, kMirror, kSize);
  const image::CompareResult ownVsHost = compareOn(own.image, hostMaps.image, mirror);
  const image::CompareResult noneVsHost = compareOn(unshadowed.image, hostMaps.image, mirror);
  std::printf("on the mirror, against host shadow maps: own mean %.6f, unshadowed mean %.6f\n",
              ownVsHost.meanAbsError, noneVsHost.meanAbsError);
  EXPECT_GT(noneVsHost.meanAbsError, 0.002);  // the reflected shadows matter here
  EXPECT_LT(ownVsHost.meanAbsError, 0.05 * noneVsHost.meanAbsError);
}

// Two frame slots, the sphere moved between frames: each frame's own maps are
// drawn in its slot from that frame's instances, so they follow the moving
// caster exactly as the host's redrawn maps do.
TEST_F(ApiOwnShadowsTest, ModuleShadowsFollowAMovingCasterInEachSlot) {
  const passes_test::TestScene t = passes_test::contactScene();
  host::RenderHostOptions options;
  options.framesInFlight = 2;
  options.shadows = Shadows::ModulePass;
  TestHost own = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  options.shadows = Shadows::HostMaps;
  TestHost hostMaps = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  const glm::vec3 sphere0 = glm::vec3(t.scene.instances[kSphere].transform[3]);
  Frame previous;
  for (uint32_t f = 0; f < 3; ++f) {
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(0.25f * float(f), 0.0f, 0.0f)) *
                            t.scene.instances[kSphere].transform;
    moveInstance(ctx(), commandPool(), own, kSphere, moved);
    moveInstance(ctx(), commandPool(), hostMaps, kSphere, moved);
    const Frame ownFrame = renderFrame(ctx(), commandPool(), own, t.camera, f % 2);
    const Frame hostFrame = renderFrame(ctx(), commandPool(), hostMaps, t.camera, f % 2);
    const image::Mask mirror = idMask(hostFrame.instanceIds, kMirror, kSize);
    const double error = compareOn(ownFrame.image, hostFrame.image, mirror).meanAbsError;
    std::printf("frame %u (sphere at x %.2f): own vs host maps mean %.6f\n", f,
                double(sphere0.x) + 0.25 * f, error);
    EXPECT_LT(error, 1e-4) << "frame " << f;
    if (f > 0) {
      const double change = compareOn(ownFrame.image, previous.image, mirror).meanAbsError;
      EXPECT_GT(change, 10 * error + 1e-4) << "frame " << f << ": the reflection did not change";
    }
    previous = ownFrame;
  }
  destroyTestHost(device(), hostMaps);
  destroyTestHost(device(), own);
}

TEST_F(ApiOwnShadowsTest, BadOptionsAreRefused) {
  SpecularContextDesc desc = testContextDesc(ctx());
  const float box[6] = {-1.0f, -1.0f, -1.0f, 1.0f, 1.0f, 1.0f};
  std::copy(box, box + 6, desc.ownShadowBounds);
  SpecularContext context = nullptr;
  desc.ownShadowMapSize = 8;
  EXPECT_EQ(specularCreateContext(&desc, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  desc.ownShadowMapSize = 64;
  desc.ownShadowBounds[4] = -2.0f;  // max y below min y
  EXPECT_EQ(specularCreateContext(&desc, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  desc.ownShadowBounds[4] = std::nanf("");
  EXPECT_EQ(specularCreateContext(&desc, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(context, nullptr);
  desc.ownShadowBounds[4] = 1.0f;
  ASSERT_EQ(specularCreateContext(&desc, &context), SPECULAR_SUCCESS);
  specularDestroyContext(context);
}

}  // namespace
}  // namespace spec::api_test

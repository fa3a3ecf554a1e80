// The host-engine integration on lavapipe with validation: the frame a host
// records into its own command buffer on its own device is the library's
// one-shot frame, reflections included, and the host's own messenger sees no
// warning, error or leaked object from instance creation to destruction.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/scene/builtin_scene.h"
#include "reflection/passes/reflection_frame.h"
#include "samples/integration/host_integration.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::integration {
namespace {

constexpr uint32_t kSize = 128;

// The fixture's own context renders the library's frames to compare with.
class HostIntegrationTest : public spec::testing::GpuTest {
 protected:
  reflection::ReflectionFrame libraryFrame(const scene::Scene& scene, const scene::Camera& camera,
                                           reflection::ReflectionMethod method) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = kSize;
    options.method = method;
    return reflection::renderWithReflections(ctx(), commandPool(), scene, camera, options);
  }
};

TEST_F(HostIntegrationTest, HostFrameIsTheLibraryFrameWithoutValidationMessages) {
  const scene::Scene scene = scene::makeMirrorSphereScene();
  ASSERT_FALSE(scene.cameras.empty());
  const scene::Camera& camera = scene.cameras[0];

  HostOptions options;
  options.width = options.height = kSize;
  options.validation = true;
  const HostFrame host = renderInHostEngine(scene, camera, options);
  for (const std::string& message : host.validationMessages) ADD_FAILURE() << message;
  EXPECT_TRUE(host.validationMessages.empty());

  const reflection::ReflectionFrame library =
      libraryFrame(scene, camera, reflection::ReflectionMethod::Exact);
  ASSERT_EQ(host.image.pixels.size(), library.image.pixels.size());
  float maxDifference = 0.0f;
  for (size_t i = 0; i < host.image.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
      maxDifference = std::max(
          maxDifference, std::abs(host.image.pixels[i][c] - library.image.pixels[i][c]));
  std::printf("largest difference host - library: %g\n", maxDifference);
  EXPECT_LE(maxDifference, 1.0e-6f);
  EXPECT_EQ(host.instanceIds, library.instanceIds);

  // Both frames time the same passes: the renderer's, then the method's own.
  std::vector<std::string> hostPasses, libraryPasses;
  for (const gpu::PassTime& t : host.passTimes) hostPasses.push_back(t.name);
  for (const gpu::PassTime& t : library.passTimes)
    if (t.name != "readback") libraryPasses.push_back(t.name);  // the library's own readback
  EXPECT_EQ(hostPasses, libraryPasses);

  spec::testing::writeTestImageOnFailure("host", host.image);
  spec::testing::writeTestImageOnFailure("library", library.image);
}

// The hook really recorded reflections into the host's frame: on the mirror
// sphere, the lower half shows the lit floor, which a frame without the
// method's passes lacks (a mirror without reflections is dark but for its
// direct highlights).
TEST_F(HostIntegrationTest, HostFrameShowsTheFloorInTheMirror) {
  const scene::Scene scene = scene::makeMirrorSphereScene();
  const scene::Camera& camera = scene.cameras.at(0);
  HostOptions options;
  options.width = options.height = kSize;
  options.validation = true;
  const HostFrame host = renderInHostEngine(scene, camera, options);
  EXPECT_TRUE(host.validationMessages.empty());
  const reflection::ReflectionFrame none =
      libraryFrame(scene, camera, reflection::ReflectionMethod::None);

  const image::Mask mirror = reflection::reflectorMask(scene, host.instanceIds, kSize, kSize);
  size_t mirrorPixels = 0, brighter = 0;
  for (size_t i = 0; i < mirror.values.size(); ++i) {
    if (!mirror.values[i]) continue;
    ++mirrorPixels;
    const glm::vec4 gain = host.image.pixels[i] - none.image.pixels[i];
    if (gain.r + gain.g + gain.b > 1.0e-3f) ++brighter;
  }
  std::printf("mirror pixels %zu, brighter with reflections %zu\n", mirrorPixels, brighter);
  ASSERT_GT(mirrorPixels, size_t(kSize * kSize / 20));  // the sphere fills part of the view
  // Measured: 979 of 3000 (33%) on lavapipe; the floor fills the lower half's
  // rim, the sky (background 0) the rest.
  EXPECT_GT(double(brighter), 0.2 * double(mirrorPixels));
  spec::testing::writeTestImageOnFailure("host", host.image);
  spec::testing::writeTestImageOnFailure("none", none.image);
}

}  // namespace
}  // namespace spec::integration

// SpecularLightShadow's layer counts: 0, 1, 6 (cube faces), or 2 to 4 nested
// orthographic layers (a directional light's focus first, engine/lighting's
// ShadowSettings::focus); any other count is refused, naming the light.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 64;

class ApiHostShadowsTest : public spec::testing::GpuTest {};

// The message of the frame's failure with light `light`'s shadow changed, or
// "" when it renders.
std::string frameError(const gpu::Context& ctx, VkCommandPool pool, uint32_t light, uint32_t layerCount,
                       uint32_t perspective) {
  const passes_test::TestScene t = passes_test::contactScene();
  TestHost host = createTestHost(ctx, pool, t.scene, kSize);
  std::string error;
  try {
    // The first frame plans the host's maps; the second hands in the change.
    renderFrame(ctx, pool, host, t.camera);
    SpecularLightShadow& shadow = host.host.lightShadows.at(light);
    shadow.layerCount = layerCount;
    shadow.perspective = perspective;
    shadow.firstLayer = 0;
    renderFrame(ctx, pool, host, t.camera);
  } catch (const std::exception& e) {
    error = e.what();
  }
  destroyTestHost(ctx.device, host);
  return error;
}

TEST_F(ApiHostShadowsTest, NestedOrthographicLayersAreAcceptedAndOtherCountsRefused) {
  const passes_test::TestScene t = passes_test::contactScene();
  ASSERT_GE(t.scene.lights.size(), 1u);
  // contactScene's point light has 6 layers: enough for every count here.
  EXPECT_EQ(frameError(ctx(), commandPool(), 0, 2, 0), "");
  EXPECT_EQ(frameError(ctx(), commandPool(), 0, 4, 0), "");
  for (const auto& [count, perspective] : {std::pair{3u, 1u}, std::pair{5u, 0u}, std::pair{2u, 1u}}) {
    const std::string error = frameError(ctx(), commandPool(), 0, count, perspective);
    EXPECT_NE(error.find("lightShadows[0].layerCount"), std::string::npos) << count << ": " << error;
  }
}

}  // namespace
}  // namespace spec::api_test

// Temporal reuse through the public API (SpecularContextDesc 0.3): a frame
// whose inputs are the slot's last records no solve and gives the same
// picture, SpecularFrameDesc::verticesChanged forces a solve, and a host
// built against the 0.2 header (smaller frame and stats structs) still
// records, its verticesChanged-less frames reused, its stats' 0.3 fields
// left alone.
#include <cstddef>

#include <gtest/gtest.h>

#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

using passes_test::TestScene;
using passes_test::teapotScene;

constexpr uint32_t kSize = 96;
constexpr uint32_t kUntouched = 0xABCDu;

class ApiTemporalTest : public spec::testing::GpuTest {
 protected:
  TestHost reusingHost(const TestScene& t) {
    host::RenderHostOptions options;
    options.reflectors = t.reflectors;
    options.reuseStaticSolutions = true;
    options.warmStart = true;
    return createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  }
};

TEST_F(ApiTemporalTest, AStaticFrameIsReusedUntilTheHostSaysItsVerticesChanged) {
  const TestScene t = teapotScene();
  TestHost host = reusingHost(t);
  const Frame first = renderFrame(ctx(), commandPool(), host, t.camera);
  const SpecularFrameStats solved = host.host.lastStats;
  ASSERT_EQ(solved.reflectorsOnScreen, 1u);
  EXPECT_EQ(solved.solvedReflectors, 1u);
  EXPECT_EQ(solved.reusedReflectors, 0u);

  const Frame again = renderFrame(ctx(), commandPool(), host, t.camera);
  EXPECT_EQ(host.host.lastStats.solvedReflectors, 0u);
  EXPECT_EQ(host.host.lastStats.reusedReflectors, 1u);
  EXPECT_EQ(host.host.lastStats.solvedVertices, 0u);
  EXPECT_EQ(again.image.pixels, first.image.pixels);

  host.host.verticesChanged = true;
  const Frame rewritten = renderFrame(ctx(), commandPool(), host, t.camera);
  EXPECT_EQ(host.host.lastStats.solvedReflectors, 1u) << "verticesChanged must solve again";
  EXPECT_EQ(host.host.lastStats.reusedReflectors, 0u);
  host.host.verticesChanged = false;

  // A moved camera is not static either.
  scene::Camera moved = t.camera;
  moved.eye += glm::vec3(0.01f, 0.0f, 0.0f);
  renderFrame(ctx(), commandPool(), host, moved);
  EXPECT_EQ(host.host.lastStats.solvedReflectors, 1u);
  EXPECT_EQ(host.host.lastStats.warmStartedReflectors, 1u) << "a mesh reflector warm starts";
  destroyTestHost(device(), host);
}

TEST_F(ApiTemporalTest, AHostBuiltAgainstTheOlderHeaderStillRecords) {
  const TestScene t = teapotScene();
  TestHost host = reusingHost(t);
  host.host.frameStructSize = uint32_t(offsetof(SpecularFrameDesc, verticesChanged));
  host.host.lastStats.structSize = uint32_t(offsetof(SpecularFrameStats, solvedReflectors));
  renderFrame(ctx(), commandPool(), host, t.camera);
  // The module must not read verticesChanged past the 0.2 struct's end.
  host.host.verticesChanged = true;
  host.host.lastStats.solvedReflectors = kUntouched;
  host.host.lastStats.reusedReflectors = kUntouched;
  host.host.lastStats.memoryBlocks = 0;
  renderFrame(ctx(), commandPool(), host, t.camera);
  EXPECT_EQ(host.host.lastStats.reflectorsOnScreen, 1u);
  EXPECT_EQ(host.host.lastStats.solvedVertices, 0u) << "reused: verticesChanged lies beyond the host's struct";
  EXPECT_GT(host.host.lastStats.memoryBlocks, 0u) << "0.2's fields are written";
  EXPECT_EQ(host.host.lastStats.solvedReflectors, kUntouched) << "0.3's fields are not";
  EXPECT_EQ(host.host.lastStats.reusedReflectors, kUntouched);
  destroyTestHost(device(), host);
}

}  // namespace
}  // namespace spec::api_test

// The frame API: host hooks run inside the frame after the opaque pass and
// before readback (their writes are read back), and each pass is timed.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "tests/render/render_fixture.h"

namespace spec::render::testing {
namespace {

using FrameHookTest = RenderTest;

// A host pass that clears the colour target to `value` with
// vkCmdClearColorImage: a transfer, so it leaves and re-enters the attachment
// use as the contract in frame_targets.h says.
FrameHook clearColor(glm::vec4 value, int& calls, VkImageLayout& seenLayout) {
  return [value, &calls, &seenLayout](VkCommandBuffer cmd, const FrameTargets& targets) {
    ++calls;
    seenLayout = targets.colorUse.layout;
    gpu::transitionImage(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT, targets.colorUse,
                         gpu::image_use::TransferDestination);
    VkClearColorValue clear{};
    clear.float32[0] = value.r;
    clear.float32[1] = value.g;
    clear.float32[2] = value.b;
    clear.float32[3] = value.a;
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, targets.color.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1,
                         &range);
    gpu::transitionImage(cmd, targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT,
                         gpu::image_use::TransferDestination, targets.colorUse);
  };
}

TEST_F(FrameHookTest, HookWritesAreReadBackAndIdsAreUntouched) {
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.5f));
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, 1.0f));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  int calls = 0;
  VkImageLayout seen = VK_IMAGE_LAYOUT_UNDEFINED;
  const FrameHook hooks[] = {clearColor(glm::vec4(1.0f, 2.0f, 3.0f, 4.0f), calls, seen)};
  const RenderedFrame frame = render(scene, camera, hooks);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(frame.image.at(5, 40), glm::vec4(1.0f, 2.0f, 3.0f, 4.0f));
  EXPECT_EQ(frame.instanceIds[32 * kSize + 32], 1u);  // the forward pass's ids survive
}

TEST_F(FrameHookTest, EveryPassIsTimed) {
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.5f));
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, 1.0f));
  int calls = 0;
  VkImageLayout seen = VK_IMAGE_LAYOUT_UNDEFINED;
  const FrameHook hooks[] = {clearColor(glm::vec4(0.0f), calls, seen)};
  const RenderedFrame frame = render(scene, topCamera(3.0f), hooks);
  ASSERT_EQ(frame.passTimes.size(), 4u);
  const char* names[] = {"shadow", "forward", "hooks", "readback"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(frame.passTimes[i].name, names[i]);
    EXPECT_GE(frame.passTimes[i].milliseconds, 0.0);
    EXPECT_LT(frame.passTimes[i].milliseconds, 10000.0);
  }
}

TEST_F(FrameHookTest, RendererRecordsTwoFramesInARow) {
  // The second frame starts from the first frame's readback use: the barrier
  // chain must be right for synchronization validation to stay silent. A
  // point light with shadows, so the second frame reads the first's maps.
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.5f));
  scene.lights.push_back(pointLight({0.0f, 1.0f, 0.0f}, 1.0f));
  GpuScene gpuScene = uploadScene(ctx(), commandPool(), scene);
  Renderer renderer = createRenderer(ctx(), commandPool(), gpuScene, kSize, kSize);
  const RenderedFrame first = renderToImage(ctx(), commandPool(), renderer, topCamera(3.0f));
  const RenderedFrame second = renderToImage(ctx(), commandPool(), renderer, topCamera(3.0f));
  EXPECT_EQ(first.image.pixels, second.image.pixels);
  EXPECT_EQ(first.instanceIds, second.instanceIds);
  // The shadow maps of the static scene are drawn by the first frame only.
  ASSERT_FALSE(first.passTimes.empty());
  EXPECT_EQ(first.passTimes[0].name, "shadow");
  for (const gpu::PassTime& pass : second.passTimes) EXPECT_NE(pass.name, "shadow");
  destroyRenderer(device(), renderer);
  destroyGpuScene(device(), gpuScene);
}

TEST_F(FrameHookTest, FailedCreationThrowsAndLeaksNothing) {
  // Teardown's validation check reports any object left behind.
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.5f));
  scene.lights.push_back(pointLight({0.0f, 1.0f, 0.0f}, 1.0f));
  GpuScene gpuScene = uploadScene(ctx(), commandPool(), scene);
  RendererOptions options;
  options.shadows.filterRadius = 9;
  EXPECT_THROW(createRenderer(ctx(), commandPool(), gpuScene, kSize, kSize, options), Error);
  EXPECT_THROW(createRenderer(ctx(), commandPool(), gpuScene, 0, kSize), Error);
  destroyGpuScene(device(), gpuScene);
}

}  // namespace
}  // namespace spec::render::testing

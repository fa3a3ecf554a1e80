// The public API recorded into engine/render's frames (samples/host): the
// picture against the Embree reference, the solver's answers against the CPU
// twin, moving objects
// and reflectors against the Embree reference of each frame, two frames in
// flight, and a colour target in another format with the mask from the host's
// depth.
#include <cstdio>
#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/image/compare.h"
#include "engine/render/frame_readback.h"
#include "reflection/solver/scene_solve.h"
#include "samples/host/reflection_frame.h"
#include "samples/host/world_vertices.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kMirror = 1;   // contactScene's instances: floor, mirror, touching sphere, box
constexpr uint32_t kSphere = 2;

class ApiFrameTest : public spec::testing::GpuTest {};

image::Mask idMask(const std::vector<uint32_t>& ids, uint32_t instance) {
  return api_test::idMask(ids, instance, kSize);
}

reference::ReferenceResult referenceOf(const scene::Scene& scene, const scene::Camera& camera) {
  return api_test::referenceOf(scene, camera, kSize);
}

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

TEST_F(ApiFrameTest, ExactFrameMatchesTheReference) {
  const passes_test::TestScene t = passes_test::contactScene();
  reflection::ReflectionRenderOptions options;
  options.width = options.height = kSize;
  options.reflectors = t.reflectors;
  options.method = reflection::ReflectionMethod::None;
  const reflection::ReflectionFrame none =
      reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);

  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
  destroyTestHost(device(), host);
  const reference::ReferenceResult expected = referenceOf(t.scene, t.camera);

  const image::Mask mirror = both(idMask(frame.instanceIds, kMirror), idMask(expected.instanceIds, kMirror));
  const image::CompareResult error = compareOn(frame.image, expected.image, mirror);
  const image::CompareResult unreflected = compareOn(none.image, expected.image, mirror);
  std::printf("api vs reference: mean %.5f, over threshold %.4f of %llu; method none: mean %.4f\n",
              error.meanAbsError, error.shareOverThreshold,
              static_cast<unsigned long long>(error.pixelCount), unreflected.meanAbsError);
  EXPECT_GT(error.pixelCount, 1000u);
  // Measured 0.0033 mean on lavapipe at 128x128 (method none: 0.25); the
  // bound is about 1.5x, for the +-1 px edge differences between SIMD widths.
  EXPECT_LT(error.meanAbsError, 0.005);
  EXPECT_LT(error.meanAbsError, 0.1 * unreflected.meanAbsError);
}

// The solver's answers copied out by specularCmdCopySolverResults follow the
// documented numbering (instance after instance, mesh order, P in world
// space) and agree with the CPU twin's (reflection/solver's solveScene, the
// same solver source compiled as C++ over positions transformed on the CPU).
TEST_F(ApiFrameTest, SolverResultsCopyMatchesTheCpuTwin) {
  const passes_test::TestScene t = passes_test::contactScene();
  reflection::SolverOptions cpu;
  cpu.device = reflection::SolverDevice::Cpu;
  const reflection::SceneSolve twin = reflection::solveScene(t.scene, t.camera, kSize, kSize, cpu);
  const reflection::WorldVertexLayout layout = reflection::worldVertexLayout(t.scene);
  // The copy holds every world vertex; the twin every vertex but the mirror's own.
  std::vector<gpu_shared::SolverResult> expected(layout.count);
  std::vector<bool> solvedByTwin(layout.count, false);
  for (const reflection::VertexReflection& v : twin.vertices) {
    const uint32_t index = layout.instanceBase.at(v.instance) + v.vertex;
    expected.at(index).pointLength = glm::vec4(v.point, v.pathLength);
    expected[index].status = uint32_t(v.status);
    solvedByTwin[index] = true;
  }

  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const std::vector<gpu_shared::SolverResult> got =
      solverResultsOf(ctx(), commandPool(), host, t.camera, expected.size());
  ASSERT_EQ(got.size(), expected.size());
  size_t sameStatus = 0, converged = 0;
  float worst = 0.0f;
  size_t compared = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (!solvedByTwin[i]) continue;
    ++compared;
    sameStatus += got[i].status == expected[i].status;
    if (got[i].status != SPEC_SOLVER_CONVERGED || expected[i].status != SPEC_SOLVER_CONVERGED) continue;
    ++converged;
    worst = std::max(worst, glm::length(glm::vec3(got[i].pointLength) - glm::vec3(expected[i].pointLength)));
  }
  std::printf("results: %zu of %zu same status, %zu converged, worst |dP| %.2e\n", sameStatus,
              compared, converged, double(worst));
  EXPECT_GT(compared, expected.size() / 2);
  EXPECT_GE(double(sameStatus), 0.999 * double(compared));
  EXPECT_GT(converged, compared / 4);
  // The twin's positions are transformed on the CPU, the module's on the GPU
  // (float rounding differs), so the iteration may stop elsewhere within its
  // 0.25 px tolerance: about 5 mm at this 4 m distance and 128 px over 40
  // degrees.
  EXPECT_LT(worst, 5e-3f);
  destroyTestHost(device(), host);
}

// Frame 0 as built; frame 1: the touching sphere moved to the mirror's other
// side, 10 cm off its surface; frame 2: the mirror moved too. Each frame is compared with the reference of that
// frame's scene on the pixels where both see the mirror, and must beat the
// first frame's picture (what a module that ignored motion would show).
TEST_F(ApiFrameTest, MovingObjectAndReflectorMatchTheReferenceOfEachFrame) {
  const passes_test::TestScene t = passes_test::contactScene();
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const glm::mat4 mirror0 = host.scene.instances[kMirror].transform;
  Frame first;
  for (int f = 0; f < 3; ++f) {
    if (f == 1) {  // to the other side of the mirror, as seen from the camera
      const glm::vec3 center(0.0f, 1.5f, 0.0f);
      const glm::vec3 side = glm::normalize(glm::vec3(-0.65f, -0.1f, 0.7f));
      moveInstance(ctx(), commandPool(), host, kSphere, at(center + side * 1.45f));
    }
    if (f == 2) moveInstance(ctx(), commandPool(), host, kMirror, at({0.3f, 0.0f, -0.2f}) * mirror0);
    const Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
    const reference::ReferenceResult expected = referenceOf(host.scene, t.camera);
    const image::Mask mask =
        both(idMask(frame.instanceIds, kMirror), idMask(expected.instanceIds, kMirror));
    const image::CompareResult error = compareOn(frame.image, expected.image, mask);
    std::printf("frame %d: mean error %.4f over %llu mirror pixels\n", f, error.meanAbsError,
                static_cast<unsigned long long>(error.pixelCount));
    EXPECT_GT(error.pixelCount, 1000u) << "frame " << f;
    // Measured on lavapipe at 128x128: 0.0015-0.0033 per frame (rasterized
    // shadows and the tessellation's chords against exact rays).
    EXPECT_LT(error.meanAbsError, 0.008) << "frame " << f;
    if (f == 0) {
      first = frame;
      continue;
    }
    const image::Mask stale = both(mask, idMask(first.instanceIds, kMirror));
    const image::CompareResult staleError = compareOn(first.image, expected.image, stale);
    const image::CompareResult movedError = compareOn(frame.image, expected.image, stale);
    std::printf("frame %d: first frame's picture %.4f, this frame's %.4f\n", f,
                staleError.meanAbsError, movedError.meanAbsError);
    EXPECT_LT(movedError.meanAbsError, 0.5 * staleError.meanAbsError) << "frame " << f;
  }
  destroyTestHost(device(), host);
}

// The same context, then a larger frame in the same slot: the slot's images
// are recreated for the new extent (a render area beyond them would be
// invalid), and the picture equals that of a context that never saw the
// smaller size.
TEST_F(ApiFrameTest, ResizingRecreatesTheSlotImages) {
  const passes_test::TestScene t = passes_test::contactScene();
  constexpr uint32_t kSmall = 96;
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSmall);
  renderFrame(ctx(), commandPool(), host, t.camera);
  render::Renderer larger = render::createRenderer(ctx(), commandPool(), *host.gpuScene, kSize, kSize,
                                                   host.renderer->options);
  const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
    host::recordRenderHost(cmd, host.host, larger, t.camera, targets, 0);
  };
  const render::RenderedFrame resized =
      render::renderToImage(ctx(), commandPool(), larger, t.camera, {&hook, 1});
  render::destroyRenderer(device(), larger);
  destroyTestHost(device(), host);

  TestHost fresh = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const Frame expected = renderFrame(ctx(), commandPool(), fresh, t.camera);
  destroyTestHost(device(), fresh);
  const image::Mask mirror = idMask(expected.instanceIds, kMirror);
  EXPECT_GT(mirror.values.size(), 0u);
  EXPECT_EQ(compareOn(resized.image, expected.image, mirror).maxError, 0.0);
}

// Two frames recorded into two slots and submitted back to back before either
// is waited for: each must show its own instance list, exactly as the same
// frame rendered alone.
TEST_F(ApiFrameTest, TwoFramesInFlightKeepTheirOwnState) {
  const passes_test::TestScene t = passes_test::contactScene();
  host::RenderHostOptions options;
  options.framesInFlight = 2;
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  render::Renderer second = render::createRenderer(ctx(), commandPool(), *host.gpuScene, kSize, kSize,
                                                   host.renderer->options);
  const glm::mat4 sphere0 = host.scene.instances[kSphere].transform;
  const glm::mat4 moved = at({-0.35f, 0.45f, 0.25f}) * sphere0;

  // Each state alone (slot 0, waited for).
  const Frame aloneA = renderFrame(ctx(), commandPool(), host, t.camera, 0);
  host::storeMatrix(moved, host.host.instances[kSphere].objectToWorld);
  const Frame aloneB = renderFrame(ctx(), commandPool(), host, t.camera, 0);
  host::storeMatrix(sphere0, host.host.instances[kSphere].objectToWorld);

  // Both in flight: A in slot 0 on the first renderer, B in slot 1 on the second.
  render::Renderer* renderers[] = {host.renderer.get(), &second};
  render::FrameReadback readbacks[] = {render::createFrameReadback(ctx(), {kSize, kSize}),
                                       render::createFrameReadback(ctx(), {kSize, kSize})};
  VkCommandBuffer commands[2];
  VkFence fences[2];
  for (uint32_t slot = 0; slot < 2; ++slot) {
    if (slot == 1) host::storeMatrix(moved, host.host.instances[kSphere].objectToWorld);
    commands[slot] = gpu::allocateCommandBuffer(device(), commandPool());
    fences[slot] = gpu::createFence(device());
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    ASSERT_EQ(vkBeginCommandBuffer(commands[slot], &begin), VK_SUCCESS);
    render::Renderer& renderer = *renderers[slot];
    const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
      host::recordRenderHost(cmd, host.host, renderer, t.camera, targets, slot);
    };
    render::recordFrame(commands[slot], renderer, t.camera, {&hook, 1});
    render::recordReadback(commands[slot], renderer.targets, readbacks[slot]);
    ASSERT_EQ(vkEndCommandBuffer(commands[slot]), VK_SUCCESS);
  }
  for (uint32_t slot = 0; slot < 2; ++slot) gpu::submit(ctx().queue, commands[slot], fences[slot]);
  for (uint32_t slot = 0; slot < 2; ++slot) gpu::waitForFence(device(), fences[slot]);
  const image::ImageRGBA inFlightA = render::readColor(device(), readbacks[0], {kSize, kSize});
  const image::ImageRGBA inFlightB = render::readColor(device(), readbacks[1], {kSize, kSize});

  for (uint32_t slot = 0; slot < 2; ++slot) {
    vkDestroyFence(device(), fences[slot], nullptr);
    vkFreeCommandBuffers(device(), commandPool(), 1, &commands[slot]);
    render::destroyFrameReadback(device(), readbacks[slot]);
  }
  render::destroyRenderer(device(), second);
  destroyTestHost(device(), host);

  const image::Mask mirror = idMask(aloneA.instanceIds, kMirror);
  EXPECT_EQ(compareOn(inFlightA, aloneA.image, mirror).maxError, 0.0);
  EXPECT_EQ(compareOn(inFlightB, aloneB.image, mirror).maxError, 0.0);
  // The two states differ where it matters, so the equalities above mean something.
  EXPECT_GT(compareOn(aloneA.image, aloneB.image, mirror).pixelsOverThreshold, 50u);
}

// The colour target in RGBA16F (a blit of the renderer's), the mask from the
// renderer's depth buffer: the same reflection as RGBA32F with instance ids,
// within half precision and the depth mask's contact band.
TEST_F(ApiFrameTest, HalfFloatTargetAndDepthMask) {
  const passes_test::TestScene t = passes_test::contactScene();
  TestHost idHost = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const Frame withIds = renderFrame(ctx(), commandPool(), idHost, t.camera);
  destroyTestHost(device(), idHost);

  host::RenderHostOptions options;
  options.colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  options.maskSource = SPECULAR_MASK_SOURCE_DEPTH;
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  gpu::Image half = gpu::createImage2D(ctx(), {kSize, kSize}, VK_FORMAT_R16G16B16A16_SFLOAT,
                                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  SpecularResult result = SPECULAR_ERROR_INTERNAL;
  const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
    const VkImageBlit region{{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             {{0, 0, 0}, {int(kSize), int(kSize), 1}},
                             {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                             {{0, 0, 0}, {int(kSize), int(kSize), 1}}};
    const VkImageAspectFlags color = VK_IMAGE_ASPECT_COLOR_BIT;
    const VkImageAspectFlags depth = VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    const gpu::ImageUse blitSource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
    const gpu::ImageUse blitDestination{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                        VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
    const gpu::ImageUse depthRead{VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    // The host's picture into its half-float target.
    gpu::transitionImage(cmd, targets.color.image, color, targets.colorUse,
                         blitSource);
    gpu::transitionImage(cmd, half.image, color, gpu::image_use::Undefined,
                         blitDestination);
    vkCmdBlitImage(cmd, targets.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, half.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    gpu::transitionImage(cmd, half.image, color, blitDestination,
                         gpu::image_use::ColorAttachment);
    gpu::transitionImage(cmd, targets.depthStencil.image, depth, targets.depthStencilUse, depthRead);
    // The module on it, masked by the host's depth.
    SpecularFrameDesc frame =
        host::renderHostFrame(host.host, *host.renderer, t.camera, targets.extent, 0);
    frame.colorImage = half.image;
    frame.colorView = half.view;
    frame.maskView = targets.depthStencil.depthView;
    frame.maskLayout = depthRead.layout;
    result = specularRecordFrame(host.host.context, cmd, &frame, nullptr);
    // Back into the renderer's float target for its readback, uses restored.
    gpu::transitionImage(cmd, targets.depthStencil.image, depth, depthRead, targets.depthStencilUse);
    gpu::transitionImage(cmd, half.image, color, gpu::image_use::ColorAttachment,
                         blitSource);
    gpu::transitionImage(cmd, targets.color.image, color, blitSource,
                         blitDestination);
    vkCmdBlitImage(cmd, half.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, targets.color.image,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    gpu::transitionImage(cmd, targets.color.image, color, blitDestination,
                         targets.colorUse);
  };
  const render::RenderedFrame rendered =
      render::renderToImage(ctx(), commandPool(), *host.renderer, t.camera, {&hook, 1});
  gpu::destroyImage(device(), half);
  destroyTestHost(device(), host);
  ASSERT_EQ(result, SPECULAR_SUCCESS);

  const image::Mask mirror = idMask(withIds.instanceIds, kMirror);
  const image::CompareResult error = compareOn(rendered.image, withIds.image, mirror);
  image::CompareResult unreflected;
  {
    reflection::ReflectionRenderOptions none;
    none.width = none.height = kSize;
    none.method = reflection::ReflectionMethod::None;
    const reflection::ReflectionFrame plain =
        reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, none);
    unreflected = compareOn(rendered.image, plain.image, mirror);
  }
  std::printf("RGBA16F + depth mask vs RGBA32F + ids: mean %.5f, over threshold %.4f; vs none %.4f\n",
              error.meanAbsError, error.shareOverThreshold, unreflected.meanAbsError);
  EXPECT_LT(error.meanAbsError, 0.002);
  EXPECT_LT(error.shareOverThreshold, 0.01);
  EXPECT_GT(unreflected.meanAbsError, 0.05);
}

}  // namespace
}  // namespace spec::api_test

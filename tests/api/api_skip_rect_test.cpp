// SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT: the reflected scene is drawn only on
// the mirror's screen rectangle, and the reflected triangles that cover no
// pixel centre of it are dropped by the compaction; on a sphere mirror an
// instance whose reflections all land outside it is not solved either. Seen
// to skip (fewer reflected triangles in the indirect draws, fewer vertices
// solved) and to leave the picture as it is.
#include <gtest/gtest.h>

#include <cstring>

#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/image/compare.h"
#include "reflection/api/api_state.h"
#include "samples/bench/bench_scenes.h"
#include "samples/host/reflection_frame.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

using reflection::ReflectionFrame;
using reflection::ReflectionRenderer;

class SkipRectTest : public GpuTest {
 protected:
  struct Run {
    ReflectionFrame frame;
    SpecularFrameStats stats{};
    uint64_t indexedTriangles = 0;  // the reflected scene's indexed draws, all instances
    uint64_t drawnTriangles = 0;    // those and the edge pass's pieces
  };

  // The reflected triangles in reflector 0's indirect commands of slot 0.
  uint64_t indexedTriangles(const ReflectionRenderer& r, uint32_t instances) {
    const gpu::Buffer& commands = r.exact.context->slots.at(0).reflectors.at(0).commands;
    const VkDeviceSize bytes = instances * sizeof(VkDrawIndexedIndirectCommand);
    EXPECT_GE(commands.size, bytes);
    gpu::Buffer readback = gpu::createBuffer(ctx(), bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                             gpu::MemoryDomain::Readback);
    gpu::submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
      const VkBufferCopy copy{0, 0, bytes};
      vkCmdCopyBuffer(cmd, commands.buffer, readback.buffer, 1, &copy);
    });
    gpu::invalidateBuffer(device(), readback);
    std::vector<VkDrawIndexedIndirectCommand> draws(instances);
    std::memcpy(draws.data(), readback.mapped, bytes);
    gpu::destroyBuffer(device(), readback);
    uint64_t triangles = 0;
    for (const VkDrawIndexedIndirectCommand& d : draws) triangles += d.indexCount / 3;
    return triangles;
  }

  Run render(const scene::Scene& s, uint32_t disabledRules,
             SpecularEdges edges = SPECULAR_EDGES_CLIP_AND_REFINE) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = 128;
    options.disabledSkipRules = disabledRules;
    options.edges = edges;
    ReflectionRenderer r = reflection::createReflectionRenderer(ctx(), commandPool(), s, options);
    Run run;
    run.frame = reflection::renderReflectionFrame(ctx(), commandPool(), r, s.cameras.at(0));
    run.stats = r.exact.lastStats;
    run.indexedTriangles = indexedTriangles(r, uint32_t(s.instances.size()));
    run.drawnTriangles = run.indexedTriangles + run.frame.solves.at(0).edges.extraTriangles;
    reflection::destroyReflectionRenderer(device(), r);
    return run;
  }

  // The picture with the rule on is the one without it: only triangles that
  // make no fragment were dropped (two drawings of a frame may still differ
  // at a pixel where reflected triangles overlap at one depth: their order
  // follows atomics).
  static void expectSamePicture(const Run& on, const Run& off) {
    const image::CompareResult all = image::compareImages(on.frame.image, off.frame.image);
    EXPECT_LE(all.pixelsOverThreshold, 2u) << "largest error " << all.maxError << " at " << all.maxErrorX
                                           << ", " << all.maxErrorY;
    EXPECT_LE(all.meanAbsError, 1e-4);
  }
};

// The mirror at the view's right edge, most objects beyond the view on its
// right: their reflections land on the mirror's part off screen.
TEST_F(SkipRectTest, ReflectionsOffScreenAreNotDrawnAndThePictureStays) {
  const scene::Scene s = bench::makeScalingScene(20000, bench::CloudLayout::OffScreenReflections);
  const Run on = render(s, 0);
  const Run off = render(s, SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT);
  ASSERT_GT(on.indexedTriangles, 0u);  // the objects around the mirror are still drawn
  EXPECT_LT(double(on.drawnTriangles), 0.5 * double(off.drawnTriangles))
      << on.drawnTriangles << " against " << off.drawnTriangles;
  // Most of those objects' reflections are proved off screen before the
  // solve (sphere_lens.h): they are not solved either.
  EXPECT_LT(double(on.stats.solvedVertices), 0.5 * double(off.stats.solvedVertices))
      << on.stats.solvedVertices << " against " << off.stats.solvedVertices;
  // The mirror is on screen and shows something.
  uint64_t mirrorPixels = 0;
  for (uint8_t m : on.frame.reflectorMask.values) mirrorPixels += m != 0;
  EXPECT_GT(mirrorPixels, 500u);
  expectSamePicture(on, off);
}

// Objects 45 to 90 mirror radii away reflect to a pixel or less: most of
// their reflected triangles fall between pixel centres (solved, here: the
// environment map's rule, which would take them, is off in both).
TEST_F(SkipRectTest, SubPixelReflectedTrianglesAreNotDrawnAndThePictureStays) {
  const scene::Scene s = bench::makeScalingScene(20000, bench::CloudLayout::Distant);
  const Run on = render(s, SPECULAR_SKIP_DISTANT_BY_ENVMAP);
  const Run off = render(s, SPECULAR_SKIP_DISTANT_BY_ENVMAP | SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT);
  ASSERT_GT(on.indexedTriangles, 0u);
  EXPECT_LT(double(on.drawnTriangles), 0.5 * double(off.drawnTriangles))
      << on.drawnTriangles << " against " << off.drawnTriangles;
  expectSamePicture(on, off);
}

// The paper's edges: the same in the compaction without the edge pass.
TEST_F(SkipRectTest, WithThePapersEdgesTheCompactionCullsToo) {
  const scene::Scene s = bench::makeScalingScene(20000, bench::CloudLayout::Distant);
  const Run on = render(s, SPECULAR_SKIP_DISTANT_BY_ENVMAP, SPECULAR_EDGES_VERTICES);
  const Run off = render(s, SPECULAR_SKIP_DISTANT_BY_ENVMAP | SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT,
                         SPECULAR_EDGES_VERTICES);
  ASSERT_GT(on.indexedTriangles, 0u);
  EXPECT_LT(double(on.drawnTriangles), 0.5 * double(off.drawnTriangles))
      << on.drawnTriangles << " against " << off.drawnTriangles;
  expectSamePicture(on, off);
}

}  // namespace
}  // namespace spec::testing

// Several reflections per vertex (SpecularContextDesc::severalReflections): a
// star-shaped mesh reflector that is not convex is split into patches of one
// curvature class, each solved, masked and composited on its own. The teapot
// body's split finds its lid's dome, neck and crease apart from the body; a
// convex mesh stays whole; the teapot's picture, its lid above all, comes
// closer to the Embree reference than with one reflection per vertex; the
// body alone on screen is still solved again and filtered; and temporal
// reuse treats the patches as their one reflector.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/procedural.h"
#include "reflection/api/reflector_patches.h"
#include "samples/host/world_vertices.h"
#include "tests/api/api_test_host.h"
#include "tests/api/patch_split_support.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

reflection::api::PatchSplit split(const scene::Mesh& mesh) { return splitMesh(mesh, glm::vec3(0.0f)).split; }

// The lowest and highest y of patch k's vertices, and its largest distance from the axis.
struct PatchExtent {
  float minY = 1e9f, maxY = -1e9f, maxRadius = 0.0f;
};

PatchExtent extent(const scene::Mesh& mesh, const reflection::api::PatchSplit& s, uint32_t k) {
  PatchExtent e;
  for (uint32_t j = 0; j < s.triangleCount[k]; ++j) {
    const uint32_t t = s.order[s.firstTriangle[k] + j];
    for (int c = 0; c < 3; ++c) {
      const glm::vec3 p = mesh.vertices[mesh.indices[3 * t + c]].position;
      e.minY = std::min(e.minY, p.y);
      e.maxY = std::max(e.maxY, p.y);
      e.maxRadius = std::max(e.maxRadius, std::sqrt(p.x * p.x + p.z * p.z));
    }
  }
  return e;
}

TEST(ReflectorPatches, TheTeapotLidsDomeNeckAndCreaseArePatchesOfTheirOwn) {
  const scene::Mesh body = scene::makeTeapot(12).body;
  const reflection::api::PatchSplit s = split(body);
  ASSERT_GE(s.count, 4u);
  uint32_t total = 0;
  for (uint32_t k = 0; k < s.count; ++k) total += s.triangleCount[k];
  EXPECT_EQ(total, body.indices.size() / 3);
  // Newell's units: the lid's neck (concave) runs from radius 0.2 at y 2.7
  // down to about 0.77 at y 2.56, its dome (convex) on to 1.3 at y 2.4; the
  // crease at radius 1.3, y 2.4, is where the lid meets the flat ring.
  bool neck = false, dome = false, crease = false;
  for (uint32_t k = 1; k < s.count; ++k) {
    const PatchExtent e = extent(body, s, k);
    std::printf("patch %u: %u triangles, y %.3f..%.3f, radius up to %.3f\n", k, s.triangleCount[k], e.minY,
                e.maxY, e.maxRadius);
    neck = neck || (e.minY > 2.5f && e.maxRadius > 0.5f && e.maxRadius < 0.9f);
    dome = dome || (e.minY > 2.39f && e.maxY > 2.5f && e.maxY < 2.6f && e.maxRadius > 1.2f);
    crease = crease || (e.minY > 2.39f && e.maxY < 2.45f && e.maxRadius > 1.2f && e.maxRadius < 1.35f);
  }
  EXPECT_TRUE(neck);
  EXPECT_TRUE(dome);
  EXPECT_TRUE(crease);
  // Patch 0 is the body's convex side, the largest.
  const PatchExtent main = extent(body, s, 0);
  EXPECT_LT(main.minY, 1.0f);
  EXPECT_GT(main.maxRadius, 1.9f);
}

// Object space to the pixels of a 200x200 target (times w), seen from +z.
glm::mat4 toPixels(const glm::vec3& eye) {
  glm::mat4 viewport(1.0f);
  viewport[0][0] = viewport[1][1] = viewport[3][0] = viewport[3][1] = 100.0f;
  return viewport * glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 100.0f) *
         glm::lookAt(eye, glm::vec3(0.0f, 1.5f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

bool inside(const VkRect2D& rect, const glm::vec2& p) {
  return p.x >= float(rect.offset.x) && p.y >= float(rect.offset.y) &&
         p.x <= float(rect.offset.x + int32_t(rect.extent.width)) &&
         p.y <= float(rect.offset.y + int32_t(rect.extent.height));
}

TEST(ReflectorPatches, ALaterPatchRendersOnlyTheRectangleItsBoxCovers) {
  const scene::Mesh body = scene::makeTeapot(12).body;
  const reflection::api::PatchSplit s = split(body);
  const glm::mat4 pixels = toPixels({0.0f, 2.0f, 9.0f});
  glm::vec3 lower(1e9f), upper(-1e9f);
  for (const scene::Vertex& v : body.vertices) {
    lower = glm::min(lower, v.position);
    upper = glm::max(upper, v.position);
  }
  const VkRect2D target{{0, 0}, {200, 200}};
  const VkRect2D whole = reflection::api::patchScreenRect(pixels, lower, upper, target);
  const double wholeArea = double(whole.extent.width) * whole.extent.height;
  ASSERT_GT(wholeArea, 1000.0);
  bool neck = false;
  for (uint32_t k = 1; k < s.count; ++k) {
    const PatchExtent e = extent(body, s, k);
    if (!(e.minY > 2.5f && e.maxRadius > 0.5f && e.maxRadius < 0.9f)) continue;
    neck = true;
    const VkRect2D rect = reflection::api::patchScreenRect(pixels, s.lower[k], s.upper[k], whole);
    // Within the teapot's rectangle, a small part of it, holding every vertex of the patch.
    EXPECT_GE(rect.offset.x, whole.offset.x);
    EXPECT_GE(rect.offset.y, whole.offset.y);
    EXPECT_LE(rect.offset.x + rect.extent.width, whole.offset.x + whole.extent.width);
    EXPECT_LE(rect.offset.y + rect.extent.height, whole.offset.y + whole.extent.height);
    EXPECT_LT(double(rect.extent.width) * rect.extent.height, 0.25 * wholeArea);
    for (uint32_t j = 0; j < s.triangleCount[k]; ++j) {
      const uint32_t t = s.order[s.firstTriangle[k] + j];
      for (int c = 0; c < 3; ++c) {
        const glm::vec4 p = pixels * glm::vec4(body.vertices[body.indices[3 * t + c]].position, 1.0f);
        EXPECT_TRUE(inside(rect, glm::vec2(p) / p.w));
      }
    }
  }
  EXPECT_TRUE(neck);
  // A box partly behind the eye keeps the rectangle it is given; one outside it covers nothing.
  const VkRect2D behind = reflection::api::patchScreenRect(toPixels({0.0f, 1.5f, 0.5f}), lower, upper, whole);
  EXPECT_EQ(behind.extent.width, whole.extent.width);
  EXPECT_EQ(behind.extent.height, whole.extent.height);
  const VkRect2D corner{{0, 0}, {5, 5}};
  EXPECT_EQ(reflection::api::patchScreenRect(pixels, lower, upper, corner).extent.width, 0u);
}

TEST(ReflectorPatches, AConvexMeshStaysOnePatch) {
  EXPECT_EQ(split(scene::makeUvSphere(1.0f, 64, 32)).count, 1u);
}

constexpr uint32_t kSize = 160;
constexpr uint32_t kBody = 1;  // teapotScene: floor, body, spout, handle, knob, ball, box

class ApiSeveralReflectionsTest : public spec::testing::GpuTest {};

TEST_F(ApiSeveralReflectionsTest, TheTeapotComesCloserToTheReferenceWithEveryReflection) {
  passes_test::TestScene t = passes_test::teapotScene();
  // From above, where the lid (at 1.08 m, radius 0.52 m on a body 1.26 m
  // high) takes a third of the teapot's pixels.
  t.camera.eye = {0.3f, 3.0f, 1.8f};
  t.camera.target = {0.0f, 1.0f, 0.0f};
  t.camera.yfovDegrees = 30.0f;
  const reference::ReferenceResult expected = referenceOf(t.scene, t.camera, kSize);
  image::CompareResult error[2];
  for (int all = 0; all < 2; ++all) {
    host::RenderHostOptions options;
    options.severalReflections = all == 1;
    TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
    const Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
    const image::Mask body = both(idMask(frame.instanceIds, kBody, kSize), idMask(expected.instanceIds, kBody, kSize));
    error[all] = compareOn(frame.image, expected.image, body);
    std::printf("teapot, %s: mean %.5f over %llu pixels\n", all ? "every reflection" : "one reflection",
                error[all].meanAbsError, static_cast<unsigned long long>(error[all].pixelCount));
    destroyTestHost(device(), host);
  }
  // Measured on lavapipe at 160x160: 0.0435 with one reflection per vertex
  // (the lid's dome, neck and crease drawn with the body's reflection or
  // none), 0.0116 with every reflection.
  EXPECT_GT(error[1].pixelCount, 10000u);
  EXPECT_LT(error[1].meanAbsError, 0.02);
  EXPECT_LT(error[1].meanAbsError, 0.5 * error[0].meanAbsError);
}

// Seen from the side at the height of the belly, the lid and the foot off
// screen: no patch but the body (patch 0) is planned. Its arc start still
// ends on the lid for some vertices, and at a crease some solves run out of
// iterations; patch 0's second solve and filter (an answer off the patch or
// unconverged is no reflection) must run all the same. They were skipped when
// no later patch was planned, leaving such answers to be drawn (measured on
// lavapipe: 527 answers on the lid and 1 unconverged then, none now).
TEST_F(ApiSeveralReflectionsTest, TheBodyAloneOnScreenIsStillSolvedAgainAndFiltered) {
  passes_test::TestScene t = passes_test::teapotScene();
  t.camera.eye = {0.0f, 0.55f, 2.6f};
  t.camera.target = {0.0f, 0.55f, 0.0f};
  t.camera.yfovDegrees = 14.0f;
  const uint32_t count = reflection::worldVertexLayout(t.scene).count;
  host::RenderHostOptions options;
  options.severalReflections = true;
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  const std::vector<gpu_shared::SolverResult> got = solverResultsOf(ctx(), commandPool(), host, t.camera, count);
  destroyTestHost(device(), host);
  ASSERT_EQ(got.size(), count);
  uint32_t converged = 0, onLid = 0, unconverged = 0;
  for (uint32_t i = 0; i < count; ++i) {
    if (got[i].status == SPEC_SOLVER_MAX_ITERATIONS) ++unconverged;
    if (got[i].status != SPEC_SOLVER_CONVERGED) continue;
    ++converged;
    onLid += got[i].pointLength.y > 0.98f;  // above the rim (Newell's y 2.4 at 0.4 m per unit)
  }
  std::printf("patch 0 alone: %u converged, %u of them on the lid, %u unconverged\n", converged, onLid,
              unconverged);
  EXPECT_GT(converged, count / 4);
  EXPECT_EQ(onLid, 0u);
  EXPECT_EQ(unconverged, 0u);
}

// With temporal reuse on, the patches count as their reflector: a static
// frame reuses them all (one reused reflector, the same picture), and a moved
// camera solves them again, warm started, as close to its reference.
TEST_F(ApiSeveralReflectionsTest, PatchesAreReusedAndWarmStartedWithTheirReflector) {
  passes_test::TestScene t = passes_test::teapotScene();
  t.camera.eye = {0.3f, 3.0f, 1.8f};
  t.camera.target = {0.0f, 1.0f, 0.0f};
  t.camera.yfovDegrees = 30.0f;
  host::RenderHostOptions options;
  options.severalReflections = true;
  options.warmStart = true;
  options.reuseStaticSolutions = true;
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize, options);
  const Frame first = renderFrame(ctx(), commandPool(), host, t.camera);
  EXPECT_EQ(host.host.lastStats.reflectorsOnScreen, 1u);
  EXPECT_EQ(host.host.lastStats.solvedReflectors, 1u);
  const Frame again = renderFrame(ctx(), commandPool(), host, t.camera);
  EXPECT_EQ(host.host.lastStats.reusedReflectors, 1u);
  EXPECT_EQ(host.host.lastStats.solvedVertices, 0u);
  const image::Mask body = idMask(first.instanceIds, kBody, kSize);
  // The same solution drawn again: equal but where reflected triangles overlap
  // at one depth, since their draw order follows the passes' atomics (one
  // suite run under load measured 0.00025 here, others 0).
  EXPECT_LT(compareOn(again.image, first.image, body).meanAbsError, 2e-3);

  scene::Camera moved = t.camera;
  moved.eye += glm::vec3(0.02f, 0.0f, 0.0f);
  const Frame warm = renderFrame(ctx(), commandPool(), host, moved);
  EXPECT_EQ(host.host.lastStats.solvedReflectors, 1u);
  EXPECT_EQ(host.host.lastStats.warmStartedReflectors, 1u);
  const reference::ReferenceResult expected = referenceOf(t.scene, moved, kSize);
  const image::Mask movedBody =
      both(idMask(warm.instanceIds, kBody, kSize), idMask(expected.instanceIds, kBody, kSize));
  const image::CompareResult error = compareOn(warm.image, expected.image, movedBody);
  std::printf("moved camera, warm started: mean %.5f\n", error.meanAbsError);
  EXPECT_LT(error.meanAbsError, 0.02);
  destroyTestHost(device(), host);
}

}  // namespace
}  // namespace spec::api_test

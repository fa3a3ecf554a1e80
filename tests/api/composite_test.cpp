// The composite adds the reflection once per pixel, from the reflector's
// frontmost surface, whatever order its faces are drawn in: a mirror sphere
// seen from below, closed and open, against the Embree reference; and the
// built-in path's composite (reflection/passes) adds it once too.
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/render/scene_packing.h"
#include "reflection/passes/reflection_frame.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kMirror = 1;  // contactScene's instances: floor, mirror, touching sphere, box

class CompositeTest : public spec::testing::GpuTest {};

// The contact scene's mirror sphere seen from below its centre. The sphere's
// triangles run ring by ring from its top pole, so at most of its pixels the
// far (back) face, higher up, is drawn before the near face in front of it: a
// composite that keeps whatever passes a plain depth test adds the
// reflection twice there. `open`: the ring around the top pole (out of
// sight from below) removed, which makes the mesh an open one (both faces
// drawn by the host too).
passes_test::TestScene mirrorFromBelow(bool open) {
  passes_test::TestScene t = passes_test::contactScene();
  const glm::vec3 center = t.scene.instances[kMirror].transform[3];
  t.camera.eye = center + glm::vec3(0.4f, -1.0f, 4.2f);  // 0.5 m above the floor
  t.camera.target = center;
  if (open) {
    // makeUvSphere(1, 96, 48): its first 96 triangles are the ring at the pole.
    std::vector<uint32_t>& indices = t.scene.meshes[t.scene.instances[kMirror].mesh].indices;
    indices.erase(indices.begin(), indices.begin() + 3 * 96);
  }
  return t;
}

TEST_F(CompositeTest, TheReflectionIsAddedOncePerPixelWhateverTheFaceOrder) {
  for (const bool open : {false, true}) {
    const passes_test::TestScene t = mirrorFromBelow(open);
    ASSERT_EQ(render::isClosedMesh(t.scene.meshes[t.scene.instances[kMirror].mesh]), !open);
    TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
    const Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
    destroyTestHost(device(), host);
    const reference::ReferenceResult expected = referenceOf(t.scene, t.camera, kSize);
    const image::Mask mask = both(idMask(frame.instanceIds, kMirror, kSize),
                                  idMask(expected.instanceIds, kMirror, kSize));
    const image::CompareResult error = compareOn(frame.image, expected.image, mask);
    std::printf("%s mirror from below: mean error %.5f, over threshold %.4f of %llu pixels\n",
                open ? "open" : "closed", error.meanAbsError, error.shareOverThreshold,
                static_cast<unsigned long long>(error.pixelCount));
    EXPECT_GT(error.pixelCount, 2000u) << (open ? "open" : "closed");
    // Measured on lavapipe at 128x128, closed and open alike: mean 0.0032,
    // 2.3% over the threshold (tessellation chords and rasterized shadows
    // against exact rays). With the reflection added twice wherever the back
    // face came first (a plain LESS depth test): mean 0.058, 37%.
    EXPECT_LT(error.meanAbsError, 0.005) << (open ? "open" : "closed");
    EXPECT_LT(error.shareOverThreshold, 0.035) << (open ? "open" : "closed");
  }
}

// The built-in path (reflection/passes, `specular render`) adds once per
// pixel through its stencil alone, shaded by the first face drawn there.
TEST_F(CompositeTest, TheBuiltInPathAddsTheReflectionOncePerPixel) {
  const passes_test::TestScene t = mirrorFromBelow(false);
  reflection::ReflectionRenderOptions options;
  options.width = options.height = kSize;
  options.reflectors = t.reflectors;
  const reflection::ReflectionFrame frame =
      reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  const reference::ReferenceResult expected = referenceOf(t.scene, t.camera, kSize);
  const image::Mask mask = both(idMask(frame.instanceIds, kMirror, kSize),
                                idMask(expected.instanceIds, kMirror, kSize));
  const image::CompareResult error = compareOn(frame.image, expected.image, mask);
  std::printf("built-in, mirror from below: mean error %.5f, over threshold %.4f of %llu\n",
              error.meanAbsError, error.shareOverThreshold,
              static_cast<unsigned long long>(error.pixelCount));
  EXPECT_GT(error.pixelCount, 2000u);
  // Measured as for the host API above: mean 0.0032, 2.3% (0.058, 37% with
  // the reflection added twice).
  EXPECT_LT(error.meanAbsError, 0.005);
  EXPECT_LT(error.shareOverThreshold, 0.035);
}

}  // namespace
}  // namespace spec::api_test

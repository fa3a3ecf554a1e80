// The composite adds the reflection once per pixel, from the reflector's
// frontmost surface, whatever order its faces are drawn in: a mirror sphere
// seen from below, closed, open and two-sided, against the Embree reference.
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/render/scene_packing.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kMirror = 1;  // contactScene's instances: floor, mirror, touching sphere, box

class CompositeTest : public spec::testing::GpuTest {};

// How the mirror sphere's mesh is given: as built (closed); with the ring
// around its top pole (out of sight from below) removed, an open mesh (both
// faces drawn by the host too); or open with every triangle given twice, the
// second time with the other winding (a two-sided sheet as some assets make
// them): two faces at the same depth on every pixel.
enum class MirrorMesh { Closed, Open, Doubled };

const char* nameOf(MirrorMesh mesh) {
  return mesh == MirrorMesh::Closed ? "closed" : mesh == MirrorMesh::Open ? "open" : "doubled";
}

// The contact scene's mirror sphere seen from below its centre. The sphere's
// triangles run ring by ring from its top pole, so at most of its pixels the
// far (back) face, higher up, is drawn before the near face in front of it: a
// composite that keeps whatever passes a plain depth test adds the
// reflection twice there.
passes_test::TestScene mirrorFromBelow(MirrorMesh mesh) {
  passes_test::TestScene t = passes_test::contactScene();
  const glm::vec3 center = t.scene.instances[kMirror].transform[3];
  t.camera.eye = center + glm::vec3(0.4f, -1.0f, 4.2f);  // 0.5 m above the floor
  t.camera.target = center;
  std::vector<uint32_t>& indices = t.scene.meshes[t.scene.instances[kMirror].mesh].indices;
  // makeUvSphere(1, 96, 48): its first 96 triangles are the ring at the pole.
  if (mesh != MirrorMesh::Closed) indices.erase(indices.begin(), indices.begin() + 3 * 96);
  if (mesh == MirrorMesh::Doubled) {
    const size_t count = indices.size();
    for (size_t i = 0; i < count; i += 3)
      indices.insert(indices.end(), {indices[i], indices[i + 2], indices[i + 1]});
  }
  return t;
}

TEST_F(CompositeTest, TheReflectionIsAddedOncePerPixelWhateverTheFaceOrder) {
  for (const MirrorMesh mesh : {MirrorMesh::Closed, MirrorMesh::Open, MirrorMesh::Doubled}) {
    const passes_test::TestScene t = mirrorFromBelow(mesh);
    ASSERT_EQ(render::isClosedMesh(t.scene.meshes[t.scene.instances[kMirror].mesh]),
              mesh == MirrorMesh::Closed);
    TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
    const Frame frame = renderFrame(ctx(), commandPool(), host, t.camera);
    destroyTestHost(device(), host);
    const reference::ReferenceResult expected = referenceOf(t.scene, t.camera, kSize);
    const image::Mask mask = both(idMask(frame.instanceIds, kMirror, kSize),
                                  idMask(expected.instanceIds, kMirror, kSize));
    const image::CompareResult error = compareOn(frame.image, expected.image, mask);
    std::printf("%s mirror from below: mean error %.5f, over threshold %.4f of %llu pixels\n",
                nameOf(mesh), error.meanAbsError, error.shareOverThreshold,
                static_cast<unsigned long long>(error.pixelCount));
    EXPECT_GT(error.pixelCount, 2000u) << nameOf(mesh);
    // Measured on lavapipe at 128x128, all three alike: mean 0.0032, 2.3% over
    // the threshold (tessellation chords and rasterized shadows against exact
    // rays). With the reflection added twice wherever the back face came first
    // (a plain LESS depth test): mean 0.058, 37%; doubled, with the depth
    // pre-pass but no stencil guard: 0.061, 38%.
    EXPECT_LT(error.meanAbsError, 0.005) << nameOf(mesh);
    EXPECT_LT(error.shareOverThreshold, 0.035) << nameOf(mesh);
  }
}

}  // namespace
}  // namespace spec::api_test

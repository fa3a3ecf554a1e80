// Between the reflected vertices (include/specular/reflections.h's
// SpecularEdges) against the Embree reference: triangles whose reflection
// ends inside them are cut there instead of dropped, and edges whose
// reflection curves away from the chord are split.
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/image/png_io.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/passes/pixel_masks.h"
#include "tests/passes/reference_image.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::passes_test {
namespace {

using reflection::ReflectionMethod;

constexpr uint32_t kSize = 160;

class EdgesTest : public spec::testing::GpuTest {
 protected:
  reflection::ReflectionFrame exact(const TestScene& t, SpecularEdges edges) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = kSize;
    options.reflectors = t.reflectors;
    options.method = ReflectionMethod::Exact;
    options.edges = edges;
    options.keepSolverResults = false;
    return reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  }

  static reference::ReferenceResult reference(const TestScene& t) { return referenceImage(t, kSize); }
};

struct Measured {
  double meanError = 0.0;
  uint64_t missing = 0;  // mirror pixels where the reference reflects an object and exact shows none of it
};

// Over the mirror pixels of both images: the mean error, and the pixels where
// the reference shows a coarse object's reflection (its colour far from the
// grey floor and the black background) and the exact image differs by more
// than half of the channel range: whole reflected triangles missing.
Measured measure(const TestScene& t, const reflection::ReflectionFrame& frame,
                 const reference::ReferenceResult& expected) {
  const image::Mask mirror =
      both(frame.reflectorMask, reflection::reflectorMask(t.scene, expected.instanceIds, kSize, kSize));
  image::CompareOptions compare;
  compare.mask = &mirror;
  Measured m;
  m.meanError = image::compareImages(frame.image, expected.image, compare).meanAbsError;
  const image::Mask wrong = differing(frame.image, expected.image, mirror, 0.25f);
  for (uint32_t i = 0; i < kSize * kSize; ++i) {
    if (!wrong.values[i]) continue;
    const glm::vec4 e = expected.image.pixels[i];
    const float spread = std::max({e.r, e.g, e.b}) - std::min({e.r, e.g, e.b});
    if (spread > 0.1f) ++m.missing;  // coloured: the red box or the green icosahedron
  }
  return m;
}

// The coarse-contact scene with the edges `before` and `after`, measured
// against the reference (printed, and the images written when the test fails).
class CoarseContact : public EdgesTest {
 protected:
  void compare(SpecularEdges beforeEdges, const char* beforeName, SpecularEdges afterEdges,
               const char* afterName) {
    const TestScene t = coarseContactScene();
    const reference::ReferenceResult expected = reference(t);
    const reflection::ReflectionFrame first = exact(t, beforeEdges);
    const reflection::ReflectionFrame second = exact(t, afterEdges);
    before = measure(t, first, expected);
    after = measure(t, second, expected);
    std::printf("coarse contact, %ux%u: %s MAE %.5f, %llu pixels missing; %s MAE %.5f, %llu\n", kSize,
                kSize, beforeName, before.meanError, (unsigned long long)before.missing, afterName,
                after.meanError, (unsigned long long)after.missing);
    images = {{beforeName, first.image}, {afterName, second.image}, {"expected", expected.image}};
  }

  void TearDown() override {
    if (HasFailure())
      for (const auto& [name, picture] : images)
        image::writePng((spec::testing::testOutputDir() / ("coarse_contact." + name + ".png")).string(),
                        picture);
    EdgesTest::TearDown();
  }

  Measured before, after;
  std::vector<std::pair<std::string, image::ImageRGBA>> images;
};

TEST_F(CoarseContact, NoReflectedTriangleIsLost) {
  compare(SPECULAR_EDGES_VERTICES, "vertices", SPECULAR_EDGES_CLIP, "clipped");
  // Measured on lavapipe at 160x160 (2026-12-15): vertices only MAE 0.0314 with
  // 439 pixels missing (the box's reflection gone: each of its triangles has
  // a corner inside the sphere or beyond its contour); clipped MAE 0.0047 with
  // 27, along the reflected edges. Bounds about 1.5x the clipped measurement,
  // for the +-1 px differences along edges between lavapipe hosts of 128- and
  // 256-bit SIMD.
  EXPECT_LE(after.missing, 40u);
  EXPECT_LT(after.meanError, 0.007);
}

// The coarse objects' reflected edges are arcs on the sphere, drawn as straight
// chords between their reflected ends unless they are split.
TEST_F(CoarseContact, CurvedReflectionsOfLongEdgesAreRefined) {
  compare(SPECULAR_EDGES_CLIP, "chords", SPECULAR_EDGES_CLIP_AND_REFINE, "refined");
  // Measured on lavapipe at 160x160 (2026-12-15): chords MAE 0.00474 with 27
  // pixels wrong, refined 0.00238 with 3 (the reflected silhouettes of the
  // box and the icosahedron follow their arcs). Bounds about 1.5x the refined
  // measurement, for the +-1 px differences along edges between lavapipe
  // hosts of 128- and 256-bit SIMD.
  EXPECT_LT(after.meanError, 0.0036);
  EXPECT_LE(after.missing, 8u);
}

}  // namespace
}  // namespace spec::passes_test

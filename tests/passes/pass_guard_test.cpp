// Scenes that need a particular pass of the exact method, each checked through
// the host API only (renderWithReflections), so that leaving the pass out makes
// the test fail:
// - objects between the eye and a mirror keep their own pixels: on them the
//   exact image equals method none's (the stencil of the reflector's pixels in
//   the reflected-scene and composite passes);
// - a reflector that hides part of itself does not show what that hidden part
//   reflects (the depth of its frontmost back faces), as in the Embree
//   reference.
// The solve, compaction, mask and composite are needed by every reflection:
// without any of them the image-diff tests (image_diff_test.cpp) fail.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/image/png_io.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/passes/pixel_masks.h"
#include "tests/passes/reference_image.h"
#include "tests/passes/tolerances.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::passes_test {
namespace {

using reflection::ReflectionFrame;
using reflection::ReflectionMethod;

class PassGuardTest : public spec::testing::GpuTest {
 protected:
  ReflectionFrame render(const TestScene& t, ReflectionMethod method, uint32_t size) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = size;
    options.method = method;
    options.reflectors = t.reflectors;
    return reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  }
  static reference::ReferenceResult renderReference(const TestScene& t, uint32_t size) {
    return referenceImage(t, size);
  }
};

void writePngs(const std::string& name, const image::ImageRGBA& actual,
               const image::ImageRGBA& expected, const image::CompareOptions& compare) {
  const std::string prefix = (spec::testing::testOutputDir() / (name + ".")).string();
  image::writePng(prefix + "actual.png", actual);
  image::writePng(prefix + "expected.png", expected);
  image::writePng(prefix + "diff.png", image::makeDiffImage(actual, expected, compare));
}

// The pillar hides a band of the mirror: there the exact method must leave the
// forward pass's pixels alone, while the rest of the mirror shows reflections.
TEST_F(PassGuardTest, ObjectInFrontOfMirrorKeepsItsPixels) {
  const uint32_t size = loadTolerances().size;
  const TestScene occluded = occludedMirrorScene();
  const uint32_t pillar = uint32_t(occluded.scene.instances.size() - 1);
  const ReflectionFrame exact = render(occluded, ReflectionMethod::Exact, size);
  const ReflectionFrame none = render(occluded, ReflectionMethod::None, size);
  // Where the mirror would be seen without the pillar.
  const ReflectionFrame open = render(contactScene(), ReflectionMethod::None, size);

  const image::Mask hidden =
      both(instancePixels(exact.instanceIds, size, size, pillar), open.reflectorMask);
  image::CompareOptions compare;
  compare.mask = &hidden;
  const image::CompareResult onPillar = image::compareImages(exact.image, none.image, compare);
  compare.mask = &exact.reflectorMask;
  const image::CompareResult onMirror = image::compareImages(exact.image, none.image, compare);
  std::printf("mirror pixels hidden by the pillar %llu\n  exact vs none there: %s\n"
              "  exact vs none on the mirror: %s\n",
              (unsigned long long)count(hidden), image::formatCompareText(onPillar).c_str(),
              image::formatCompareText(onMirror).c_str());

  EXPECT_GE(double(count(hidden)), passGuardBound("min_hidden_mirror_pixels"));
  EXPECT_LE(onPillar.maxError, passGuardBound("occluder_max_error"));
  // Not vacuous: the visible mirror does show a reflection.
  EXPECT_GT(onMirror.meanAbsError, 0.01);
  if (HasFailure()) {
    compare.mask = &hidden;
    writePngs("occluded_mirror", exact.image, none.image, compare);
  }
}

// The horn hides the decal and the part of the sphere that reflects it: the
// decal must change nothing on the mirror, as in the reference.
TEST_F(PassGuardTest, ReflectorHidesWhatItsHiddenPartReflects) {
  const uint32_t size = loadTolerances().size;
  const TestScene with = selfOccludingScene();
  const uint32_t decal = uint32_t(with.scene.instances.size() - 1);
  TestScene without = with;
  without.scene.instances.pop_back();
  const ReflectionFrame exactWith = render(with, ReflectionMethod::Exact, size);
  const ReflectionFrame exactWithout = render(without, ReflectionMethod::Exact, size);
  const reference::ReferenceResult referenceWith = renderReference(with, size);
  const reference::ReferenceResult referenceWithout = renderReference(without, size);

  const image::Mask mirror = both(
      both(exactWith.reflectorMask, exactWithout.reflectorMask),
      both(reflection::reflectorMask(with.scene, referenceWith.instanceIds, size, size),
           reflection::reflectorMask(without.scene, referenceWithout.instanceIds, size, size)));
  const float threshold = float(passGuardBound("decal_change_threshold"));
  const image::Mask exactChanged = differing(exactWith.image, exactWithout.image, mirror, threshold);
  const image::Mask referenceChanged =
      differing(referenceWith.image, referenceWithout.image, mirror, threshold);
  image::Mask phantom = exactChanged;
  for (size_t i = 0; i < phantom.values.size(); ++i)
    phantom.values[i] = exactChanged.values[i] && !referenceChanged.values[i];
  image::CompareOptions compare;
  compare.mask = &phantom;
  const image::CompareResult withDecal =
      image::compareImages(exactWith.image, referenceWith.image, compare);
  const image::CompareResult withoutDecal =
      image::compareImages(exactWithout.image, referenceWith.image, compare);
  std::printf("mirror pixels %llu, decal pixels seen %llu (reference %llu); pixels the decal "
              "changes on the mirror: reference %llu, exact %llu, exact only %llu\n"
              "  exact vs reference on those: %s\n  the same without the decal: %s\n",
              (unsigned long long)count(mirror),
              (unsigned long long)count(instancePixels(exactWith.instanceIds, size, size, decal)),
              (unsigned long long)count(instancePixels(referenceWith.instanceIds, size, size, decal)),
              (unsigned long long)count(referenceChanged), (unsigned long long)count(exactChanged),
              (unsigned long long)count(phantom), image::formatCompareText(withDecal).c_str(),
              image::formatCompareText(withoutDecal).c_str());

  // The scene does what it is for: the decal is hidden, and so is its reflection.
  EXPECT_GE(double(count(mirror)), passGuardBound("min_self_occluding_mirror_pixels"));
  EXPECT_EQ(count(instancePixels(exactWith.instanceIds, size, size, decal)), 0u);
  EXPECT_EQ(count(instancePixels(referenceWith.instanceIds, size, size, decal)), 0u);
  EXPECT_LE(double(count(referenceChanged)), passGuardBound("max_decal_pixels_reference"));
  // And the exact method hides it as well.
  EXPECT_LE(double(count(phantom)), passGuardBound("max_decal_pixels_exact_only"));
  if (HasFailure()) {
    compare.mask = &mirror;
    writePngs("self_occluding", exactWith.image, referenceWith.image, compare);
  }
}

}  // namespace
}  // namespace spec::passes_test

// The box-projected environment map on open scenes (hardening issue, item
// 2): mirror spheres on a floor with no walls. Parallax correction must
// change the image and bring the floor's reflection closer to the Embree
// reference than the infinitely distant map does.
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/scene/builtin_scene.h"
#include "samples/host/reflection_frame.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/exporter_meshes.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::testing {
namespace {

constexpr uint32_t kSize = 160;

class OpenSceneParallaxTest : public GpuTest {
 protected:
  reflection::ReflectionFrame envMap(const passes_test::TestScene& t, bool parallax) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = kSize;
    options.reflectors = t.reflectors;
    options.method = reflection::ReflectionMethod::EnvMap;
    options.envMap.faceSize = 128;
    options.envMap.parallaxCorrected = parallax;
    return reflection::renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  }
};

// The built-in mirror sphere on its ground plane, as a test scene.
passes_test::TestScene mirrorSphereScene() {
  passes_test::TestScene t{"mirror_sphere", scene::makeMirrorSphereScene(), {}, {}};
  t.camera = t.scene.cameras[0];
  t.reflectors = reflection::defaultReflectorSetups(t.scene);
  return t;
}

// The same with the sphere as exporters write it: zero-area triangles at the
// poles. They once made the mesh count as open, so the cube map, captured from
// inside the unculled sphere, showed only its dark inner face: the reflector
// was black with or without parallax, and both images were byte-identical.
passes_test::TestScene exportedMirrorSphereScene() {
  passes_test::TestScene t = mirrorSphereScene();
  t.name = "exported_mirror_sphere";
  for (const scene::Instance& instance : t.scene.instances)
    if (instance.reflector) t.scene.meshes[instance.mesh] = exporterUvSphere(1.0f, 64, 32);
  return t;
}

TEST_F(OpenSceneParallaxTest, ParallaxChangesTheImageAndImprovesTheFloorsReflection) {
  // Mirror spheres on a floor with no walls: the box (the scene's bounds) is
  // the floor's extent and the sphere's height.
  for (const passes_test::TestScene& t :
       {passes_test::contactScene(), mirrorSphereScene(), exportedMirrorSphereScene()}) {
    const reflection::ReflectionFrame plain = envMap(t, false);
    const reflection::ReflectionFrame corrected = envMap(t, true);

    reference::ReferenceOptions options;
    options.width = options.height = kSize;
    options.threads = 2;
    options.progress = false;
    options.instanceIds = true;
    const reference::ReferenceResult expected = reference::renderReference(t.scene, t.camera, options);

    image::Mask mask = plain.reflectorMask;
    const image::Mask referenceMask = reflection::reflectorMask(t.scene, expected.instanceIds, kSize, kSize);
    size_t changed = 0;
    for (size_t i = 0; i < mask.values.size(); ++i) {
      mask.values[i] = mask.values[i] && referenceMask.values[i];
      changed += plain.image.pixels[i] != corrected.image.pixels[i];
    }
    image::CompareOptions compare;
    compare.mask = &mask;
    const image::CompareResult plainError = image::compareImages(plain.image, expected.image, compare);
    const image::CompareResult correctedError = image::compareImages(corrected.image, expected.image, compare);
    std::printf("[%s] changed pixels %zu\n  plain    : %s\n  parallax : %s\n", t.name.c_str(), changed,
                image::formatCompareText(plainError).c_str(), image::formatCompareText(correctedError).c_str());
    // Measured: 2839 and 1696 pixels change; the mean error on the reflector
    // drops from 0.091 to 0.037 and from 0.061 to 0.005.
    EXPECT_GT(changed, size_t(kSize) * kSize / 20) << t.name;
    EXPECT_LT(correctedError.meanAbsError, 0.5 * plainError.meanAbsError) << t.name;
    if (HasFailure()) {
      writeTestImage(t.name + "_envmap_plain", plain.image);
      writeTestImage(t.name + "_envmap_parallax", corrected.image);
      writeTestImage(t.name + "_expected", expected.image);
    }
  }
}

}  // namespace
}  // namespace spec::testing

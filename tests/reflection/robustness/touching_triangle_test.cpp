// A triangle whose vertices lie exactly on an analytic mirror sphere
// (hardening issue, item 8): each vertex is its own reflection (|PV| = 0), so
// the direction from V to the mirror is undefined there. The exact method must
// stay finite and no brighter than the Embree reference, which sees the
// triangle (a chord inside the sphere) nowhere in the mirror.
#include <algorithm>
#include <cstdio>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "samples/host/reflection_frame.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::testing {
namespace {

constexpr uint32_t kSize = 128;

scene::Scene touchingTriangleScene(float roughness) {
  scene::Scene s;
  scene::Instance& mirror = scene::addMeshInstance(s, "mirror", scene::makeUvSphere(1.0f, 64, 32),
                                                   scene::addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f), glm::mat4(1.0f));
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Sphere, glm::vec3(0.0f)};
  // (1,0,0), (0,1,0), (0,0,1): exactly on the unit sphere in float.
  scene::Mesh triangle;
  const glm::vec3 corners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const glm::vec3& c : corners) triangle.vertices.push_back({c, glm::normalize(glm::vec3(1.0f)), glm::vec2(0.0f)});
  triangle.indices = {0, 1, 2};
  scene::addMeshInstance(s, "touching triangle", triangle, scene::addMaterial(s, {0.2f, 0.8f, 0.3f}, 0.0f, roughness),
                         glm::mat4(1.0f));
  scene::Light lamp;
  lamp.position = {3.0f, 4.0f, 2.0f};
  lamp.intensity = 30.0f;
  s.lights.push_back(lamp);
  return s;
}

class TouchingTriangleTest : public GpuTest {};

TEST_F(TouchingTriangleTest, ExactMethodStaysFiniteAndWithinTheReferenceWhereVerticesTouchTheMirror) {
  scene::Camera camera;
  camera.eye = {2.2f, 2.6f, 2.4f};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.yfovDegrees = 40.0f;
  // The triangle is a chord inside the sphere: the reference sees it in no
  // pixel, whatever its roughness.
  reference::ReferenceOptions referenceOptions;
  referenceOptions.width = referenceOptions.height = kSize;
  referenceOptions.progress = false;
  referenceOptions.threads = 2;
  const reference::ReferenceResult expected =
      reference::renderReference(touchingTriangleScene(1.0f), camera, referenceOptions);
  for (float roughness : {0.0f, 0.3f, 1.0f}) {
    const scene::Scene s = touchingTriangleScene(roughness);
    reflection::ReflectionRenderOptions options;
    options.width = options.height = kSize;
    options.method = reflection::ReflectionMethod::Exact;
    const reflection::ReflectionFrame exact = reflection::renderWithReflections(ctx(), commandPool(), s, camera, options);
    float exactMax = 0.0f, expectedMax = 0.0f;
    size_t nonFinite = 0;
    for (size_t i = 0; i < exact.image.pixels.size(); ++i) {
      const glm::vec3 e(exact.image.pixels[i]), r(expected.image.pixels[i]);
      if (!(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z))) {
        ++nonFinite;
        continue;
      }
      if (!exact.reflectorMask.values[i]) continue;
      exactMax = std::max({exactMax, e.x, e.y, e.z});
      expectedMax = std::max({expectedMax, r.x, r.y, r.z});
    }
    std::printf("roughness %.1f: brightest reflector pixel exact %g, reference %g, non-finite %zu\n", roughness,
                exactMax, expectedMax, nonFinite);
    // Before the guard: 290 (roughness 0), 1.6e5 (0.3) and 2e7 (1) against the reference's 216.
    EXPECT_EQ(nonFinite, 0u);
    EXPECT_LT(exactMax, 2.0f * expectedMax + 0.05f) << "roughness " << roughness;
    if (HasFailure()) {
      writeTestImage("exact", exact.image);
      writeTestImage("expected", expected.image);
    }
  }
}

}  // namespace
}  // namespace spec::testing

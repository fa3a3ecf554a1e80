// Known answers for direct lighting: the forward pass against shading.h's C++
// side evaluated at the exact point and view of each pixel, and shading.h
// against closed forms.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/scene/light_data.h"
#include "shared/shading.h"
#include "tests/render/render_fixture.h"
#include "tests/support/test_output.h"

namespace spec::render::testing {
namespace {

constexpr float kPi = 3.14159265358979f;
const glm::vec3 kAlbedo(0.8f, 0.6f, 0.4f);

// Relative difference per channel, against the larger of |expected| and 1e-4
// (so values near 0 compare absolutely).
float relativeError(glm::vec3 actual, glm::vec3 expected) {
  const glm::vec3 scale = glm::max(glm::abs(expected), glm::vec3(1.0e-4f));
  const glm::vec3 error = glm::abs(actual - expected) / scale;
  return std::max({error.x, error.y, error.z});
}

// Every plane pixel against shading.h at that pixel's point and view.
void expectPlaneMatchesShading(const scene::Scene& scene, const scene::Camera& camera,
                               const RenderedFrame& frame, float tolerance) {
  int checked = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      if (frame.instanceIds[y * kSize + x] != 1) continue;
      const glm::vec3 point = *planePoint(camera, x, y);
      const glm::vec3 expected =
          expectedRadiance(scene, scene.materials[0], kAlbedo, point, camera.eye);
      const glm::vec3 actual(frame.image.at(x, y));
      // Skip the pixels whose neighbourhood crosses the plane's edge.
      if (std::max(std::abs(point.x), std::abs(point.z)) > 0.45f * 4.0f) continue;
      ASSERT_LT(relativeError(actual, expected), tolerance) << "pixel " << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, int(kSize * kSize / 2));
}

TEST(ShadingClosedForm, MatteHeadOnIsAlbedoOverPiPlusSpecularTerm) {
  // n = l = v: D = 1/(pi a^2) with a = 1, V = 1/4, F = F0 = 0.04.
  const glm::vec3 n(0.0f, 1.0f, 0.0f);
  const glm::vec3 f = gpu_shared::brdfCosine(n, n, n, kAlbedo, 0.0f, 1.0f);
  const glm::vec3 closedForm = kAlbedo / kPi + glm::vec3(0.04f * 0.25f / kPi);
  EXPECT_LT(relativeError(f, closedForm), 1.0e-5f);
}

TEST(ShadingClosedForm, PointIrradianceFallsOffWithInverseSquare) {
  const auto light = scene::toLightData(pointLight(glm::vec3(0.0f, 2.0f, 0.0f), 10.0f));
  EXPECT_NEAR(gpu_shared::lightIrradiance(light, glm::vec3(0.0f)).x, 10.0f / 4.0f, 1.0e-5f);
  EXPECT_NEAR(gpu_shared::lightIrradiance(light, glm::vec3(0.0f, -2.0f, 0.0f)).x, 10.0f / 16.0f,
              1.0e-5f);
}

using KnownAnswerTest = RenderTest;

TEST_F(KnownAnswerTest, DirectionalHeadOnMatchesFormulaAndClosedForm) {
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  const float lux = 3.0f;
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, lux));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  const RenderedFrame frame = render(scene, camera);

  // The centre 2x2 pixels see the plane almost exactly head-on.
  const glm::vec3 closedForm = lux * (kAlbedo / kPi + glm::vec3(0.01f / kPi));
  for (uint32_t y = kSize / 2 - 1; y <= kSize / 2; ++y) {
    for (uint32_t x = kSize / 2 - 1; x <= kSize / 2; ++x) {
      EXPECT_LT(relativeError(glm::vec3(frame.image.at(x, y)), closedForm), 0.01f)
          << "pixel " << x << "," << y;
      EXPECT_EQ(frame.image.at(x, y).w, 1.0f);
    }
  }
  expectPlaneMatchesShading(scene, camera, frame, 0.01f);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(KnownAnswerTest, ObliqueDirectionalLightHasNoShadowAcne) {
  // At 60 degrees from the normal a receiver's depth varies fast across a
  // shadow texel: without enough bias it would shadow itself in stripes.
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  scene.lights.push_back(directionalLight({std::sin(1.047f), -std::cos(1.047f), 0.3f}, 2.0f));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  const RenderedFrame frame = render(scene, camera);
  expectPlaneMatchesShading(scene, camera, frame, 0.01f);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(KnownAnswerTest, PointLightInverseSquareAtThePixelBelowIt) {
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  const float candela = 12.0f, height = 1.5f;
  scene.lights.push_back(pointLight({0.0f, height, 0.0f}, candela));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  const RenderedFrame frame = render(scene, camera);
  ASSERT_EQ(lastShadowPlan.layers.size(), 6u);  // a cube shadow map

  // Below the light, l = n and nearly v = n: E = I / h^2.
  const glm::vec3 closedForm =
      candela / (height * height) * (kAlbedo / kPi + glm::vec3(0.01f / kPi));
  EXPECT_LT(relativeError(glm::vec3(frame.image.at(kSize / 2, kSize / 2)), closedForm), 0.01f);
  expectPlaneMatchesShading(scene, camera, frame, 0.01f);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(KnownAnswerTest, SpotLightInsideAndOutsideItsCone) {
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  const float candela = 12.0f, height = 1.5f;
  scene.lights.push_back(spotLight({0.0f, height, 0.0f}, {0.0f, -1.0f, 0.0f}, candela, 0.3f, 0.5f));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  const RenderedFrame frame = render(scene, camera);
  ASSERT_EQ(lastShadowPlan.layers.size(), 1u);  // one perspective layer

  const glm::vec3 closedForm =
      candela / (height * height) * (kAlbedo / kPi + glm::vec3(0.01f / kPi));
  EXPECT_LT(relativeError(glm::vec3(frame.image.at(kSize / 2, kSize / 2)), closedForm), 0.01f);
  // A corner of the view lies outside the outer cone (tan 0.5 * 1.5 = 0.82 m).
  EXPECT_EQ(glm::vec3(frame.image.at(2, 2)), glm::vec3(0.0f));
  expectPlaneMatchesShading(scene, camera, frame, 0.01f);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(KnownAnswerTest, WideSpotLightUsesCubeFacesAndMatchesFormula) {
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  scene.lights.push_back(spotLight({0.3f, 1.0f, -0.2f}, {0.2f, -1.0f, 0.1f}, 5.0f, 0.9f, 1.4f));
  const scene::Camera camera = topCamera(3.0f, 40.0f);
  const RenderedFrame frame = render(scene, camera);
  ASSERT_EQ(lastShadowPlan.layers.size(), 6u);
  expectPlaneMatchesShading(scene, camera, frame, 0.01f);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(KnownAnswerTest, EmissiveIsAddedAndNothingElseWithoutLights) {
  scene::Scene scene = planeScene(4.0f, kAlbedo);
  scene.materials[0].emissive = glm::vec3(0.25f, 0.5f, 2.0f);
  const RenderedFrame frame = render(scene, topCamera(3.0f, 40.0f));
  EXPECT_EQ(frame.image.at(kSize / 2, kSize / 2), glm::vec4(0.25f, 0.5f, 2.0f, 1.0f));
}

TEST_F(KnownAnswerTest, EmptySceneIsBackgroundEverywhere) {
  const RenderedFrame frame = render(scene::Scene{}, topCamera(3.0f));
  for (size_t i = 0; i < frame.image.pixels.size(); ++i) {
    ASSERT_EQ(frame.image.pixels[i], glm::vec4(0.0f));
    ASSERT_EQ(frame.instanceIds[i], 0u);
  }
}

}  // namespace
}  // namespace spec::render::testing

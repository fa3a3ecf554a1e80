// ShadowSettings::focus: a directional light's finer first layer over a box,
// its depth over the whole scene, and the cases that add no layer.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/lighting/shadow_frusta.h"
#include "engine/scene/light_data.h"
#include "tests/render/render_fixture.h"

namespace spec::render::testing {
namespace {

using namespace spec::lighting;

const glm::vec3 kLo(-4.0f, 0.0f, -3.0f), kHi(4.0f, 3.0f, 3.0f);  // a room
const ShadowFocus kTeapot{glm::vec3(-0.3f, 0.9f, -0.3f), glm::vec3(0.3f, 1.3f, 0.3f)};

std::array<glm::vec3, 8> boxCorners(glm::vec3 lo, glm::vec3 hi) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  return c;
}

ShadowPlan sunPlan(const std::optional<ShadowFocus>& focus) {
  ShadowSettings settings;
  settings.focus = focus;
  const auto sun = scene::toLightData(directionalLight({-0.35f, -1.0f, -0.25f}, 1.5f));
  return planShadows({sun}, kLo, kHi, settings);
}

TEST(ShadowFocus, DirectionalLightGetsAFinerLayerOverTheFocusFirst) {
  const ShadowPlan whole = sunPlan(std::nullopt);
  const ShadowPlan focused = sunPlan(kTeapot);
  ASSERT_EQ(whole.layers.size(), 1u);
  ASSERT_EQ(focused.layers.size(), 2u);
  EXPECT_EQ(focused.lights[0].layerCount, 2u);
  EXPECT_EQ(focused.lights[0].perspective, 0u);
  // The second layer is the whole scene's, as without a focus.
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(focused.layers[1][c][r], whole.layers[0][c][r]);
  // The texel is the focus layer's, many times finer than the room's.
  EXPECT_LT(focused.lights[0].texelSize, 0.2f * whole.lights[0].texelSize);
  // The ratio of the layers' x scales is the ratio of their texels (what the
  // lookup scales the normal offset by).
  const auto scale = [](const glm::mat4& m) { return glm::length(glm::vec3(m[0][0], m[1][0], m[2][0])); };
  EXPECT_NEAR(focused.lights[0].texelSize * scale(focused.layers[0]) / scale(focused.layers[1]),
              whole.lights[0].texelSize, 1e-3f * whole.lights[0].texelSize);
  for (const glm::vec3& corner : boxCorners(kTeapot.lo, kTeapot.hi)) {
    const glm::vec4 clip = focused.layers[0] * glm::vec4(corner, 1.0f);
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0f);
    EXPECT_LT(std::abs(clip.y / clip.w), 1.0f);
  }
}

// A caster far above the focus (a lamp under the ceiling) still shadows it:
// the focus layer's depth range holds the whole scene.
TEST(ShadowFocus, FocusLayerDepthHoldsEveryCornerOfTheScene) {
  const ShadowPlan focused = sunPlan(kTeapot);
  for (const glm::vec3& corner : boxCorners(kLo, kHi)) {
    const glm::vec4 clip = focused.layers[0] * glm::vec4(corner, 1.0f);
    EXPECT_GE(clip.z / clip.w, 0.0f);
    EXPECT_LE(clip.z / clip.w, 1.0f);
  }
}

TEST(ShadowFocus, FocusOutsideTheSceneOrAsLargeAsItAddsNoLayer) {
  EXPECT_EQ(sunPlan(ShadowFocus{glm::vec3(10.0f), glm::vec3(11.0f)}).layers.size(), 1u);
  EXPECT_EQ(sunPlan(ShadowFocus{kLo - 1.0f, kHi + 1.0f}).layers.size(), 1u);
  // Clipped to the scene: a box half outside still focuses on its inside part.
  EXPECT_EQ(sunPlan(ShadowFocus{glm::vec3(3.5f, 2.5f, 2.5f), glm::vec3(5.0f)}).layers.size(), 2u);
}

TEST(ShadowFocus, OtherLightsKeepTheirLayers) {
  ShadowSettings settings;
  settings.focus = kTeapot;
  const ShadowPlan plan = planShadows({scene::toLightData(pointLight({0, 2, 0}, 1.0f))}, kLo, kHi, settings);
  EXPECT_EQ(plan.lights[0].layerCount, 6u);
  EXPECT_EQ(plan.layers.size(), 6u);
}

TEST(ShadowFocus, NonFiniteOrInvertedFocusIsAnError) {
  EXPECT_THROW(sunPlan(ShadowFocus{glm::vec3(NAN), glm::vec3(1.0f)}), Error);
  EXPECT_THROW(sunPlan(ShadowFocus{glm::vec3(1.0f), glm::vec3(0.0f)}), Error);
}

}  // namespace
}  // namespace spec::render::testing

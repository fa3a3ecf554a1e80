// boxMayReachLayer: the per-layer instance culling of the shadow pass must
// never drop a box that reaches the layer (that would lose shadows), and it
// drops boxes wholly outside one clip plane, including behind a perspective
// layer's eye.
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/lighting/shadow_frusta.h"

namespace {

using spec::lighting::boxMayReachLayer;

// Looks down -Z from the origin, near 0.1, far 10, 90 degrees.
glm::mat4 perspectiveDownMinusZ() {
  return glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, 0.1f, 10.0f) *
         glm::lookAtRH(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
}

TEST(ShadowCulling, KeepsBoxesInsideStraddlingOrTouchingTheFrustum) {
  const glm::mat4 layer = perspectiveDownMinusZ();
  EXPECT_TRUE(boxMayReachLayer(layer, {-0.5f, -0.5f, -3.0f}, {0.5f, 0.5f, -2.0f}));   // inside
  EXPECT_TRUE(boxMayReachLayer(layer, {1.5f, -0.5f, -3.0f}, {3.5f, 0.5f, -2.0f}));    // across x = -z
  EXPECT_TRUE(boxMayReachLayer(layer, {-1.0f, -1.0f, -12.0f}, {1.0f, 1.0f, -9.0f}));  // across far
  EXPECT_TRUE(boxMayReachLayer(layer, {-20.0f, -20.0f, -5.0f}, {20.0f, 20.0f, 5.0f})); // holds the eye
  // Touching the side plane x = -z exactly at one face.
  EXPECT_TRUE(boxMayReachLayer(layer, {2.0f, -0.5f, -2.0f}, {3.0f, 0.5f, -1.0f}));
}

TEST(ShadowCulling, DropsBoxesWhollyOutsideOnePlane) {
  const glm::mat4 layer = perspectiveDownMinusZ();
  EXPECT_FALSE(boxMayReachLayer(layer, {3.0f, -0.5f, -2.0f}, {4.0f, 0.5f, -1.0f}));    // right of x = -z
  EXPECT_FALSE(boxMayReachLayer(layer, {-0.5f, 3.0f, -2.0f}, {0.5f, 4.0f, -1.0f}));    // above
  EXPECT_FALSE(boxMayReachLayer(layer, {-1.0f, -1.0f, -20.0f}, {1.0f, 1.0f, -11.0f})); // past far
  EXPECT_FALSE(boxMayReachLayer(layer, {-1.0f, -1.0f, -0.05f}, {1.0f, 1.0f, -0.01f})); // before near
  EXPECT_FALSE(boxMayReachLayer(layer, {-1.0f, -1.0f, 1.0f}, {1.0f, 1.0f, 3.0f}));     // behind the eye
}

// Every box in a point light's room is drawn into at least one cube face, and
// a box below the light only into faces that look at it.
TEST(ShadowCulling, PointLightFacesTogetherKeepEveryBox) {
  spec::gpu_shared::LightData light{};
  light.positionType = glm::vec4(0.0f, 2.0f, 0.0f, float(SPEC_LIGHT_POINT));
  light.directionRange = glm::vec4(0.0f, -1.0f, 0.0f, 0.0f);
  light.colorIntensity = glm::vec4(1.0f);
  const spec::lighting::ShadowPlan plan = spec::lighting::planShadows(
      {light}, glm::vec3(-4.0f, 0.0f, -4.0f), glm::vec3(4.0f, 3.0f, 4.0f), spec::lighting::ShadowSettings{});
  ASSERT_EQ(plan.layers.size(), 6u);
  for (float x = -3.5f; x <= 3.5f; x += 1.0f)
    for (float z = -3.5f; z <= 3.5f; z += 1.0f)
      for (float y = 0.25f; y <= 2.75f; y += 0.5f) {
        const glm::vec3 lo(x, y, z), hi(x + 0.2f, y + 0.2f, z + 0.2f);
        int faces = 0;
        for (const glm::mat4& layer : plan.layers) faces += boxMayReachLayer(layer, lo, hi) ? 1 : 0;
        EXPECT_GE(faces, 1) << "box at " << x << ", " << y << ", " << z;
      }
  // Straight below the light: the -Y face (layer 3) only.
  const glm::vec3 lo(-0.1f, 0.0f, -0.1f), hi(0.1f, 0.2f, 0.1f);
  for (size_t face = 0; face < 6; ++face)
    EXPECT_EQ(boxMayReachLayer(plan.layers[face], lo, hi), face == 3) << "face " << face;
}

}  // namespace

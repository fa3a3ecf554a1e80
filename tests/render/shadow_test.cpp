// Shadows: a box between a directional light and the plane. Direct light
// only, so fully shadowed plane pixels are exactly 0, lit ones are unchanged by
// the occluder, and the filtered penumbra stays within a bounded band around
// the exact shadow outline.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "tests/render/render_fixture.h"
#include "tests/support/test_output.h"

namespace spec::render::testing {
namespace {

using ShadowTest = RenderTest;

// Signed distance from (x, z) to the rectangle [x0, x1] x [z0, z1] (< 0 inside).
float rectangleDistance(glm::vec2 p, glm::vec2 lo, glm::vec2 hi) {
  const glm::vec2 centre = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
  const glm::vec2 d = glm::abs(p - centre) - half;
  const float outside = glm::length(glm::max(d, glm::vec2(0.0f)));
  return outside + std::min(std::max(d.x, d.y), 0.0f);
}

TEST_F(ShadowTest, OccluderShadowIsBlackWithBoundedPenumbraAndLeavesLitPixelsUnchanged) {
  const glm::vec3 albedo(0.7f);
  scene::Scene open = planeScene(6.0f, albedo);
  // Light travels along (1, -1, 0)/sqrt(2): a point (x, y, z) shadows (x + y, 0, z).
  open.lights.push_back(directionalLight({1.0f, -1.0f, 0.0f}, 2.0f));
  scene::Scene occluded = open;
  const glm::vec3 boxCentre(-1.5f, 1.5f, 0.0f), boxHalf(0.5f, 0.05f, 0.5f);
  addBox(occluded, boxCentre, boxHalf, glm::vec3(0.5f));
  const glm::vec2 shadowLo(boxCentre.x - boxHalf.x + (boxCentre.y - boxHalf.y), -boxHalf.z);
  const glm::vec2 shadowHi(boxCentre.x + boxHalf.x + (boxCentre.y + boxHalf.y), boxHalf.z);

  const scene::Camera camera = topCamera(5.0f, 50.0f);
  RendererOptions options;
  options.shadows.resolution = 256;  // coarse on purpose: a penumbra several pixels wide
  const RenderedFrame lit = render(open, camera, {}, options);
  const RenderedFrame shadowed = render(occluded, camera, {}, options);
  ASSERT_EQ(lastShadowPlan.lights.size(), 1u);

  // Penumbra half-width bound in world units on the plane: the PCF kernel
  // ((r + 1) texels each side), the normal offset, stretched by 1/cos(45)
  // along x, plus a pixel's footprint.
  const auto& shadow = lastShadowPlan.lights[0];
  const float texel = shadow.texelSize;
  const float pixel = 2.0f * camera.eye.y * std::tan(glm::radians(camera.yfovDegrees) / 2) / kSize;
  const float band = (float(shadow.filterRadius) + 1.0f + shadow.normalOffsetTexels) * texel *
                         std::sqrt(2.0f) + pixel;

  int dark = 0, penumbra = 0, unchanged = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      if (shadowed.instanceIds[y * kSize + x] != 1) continue;  // plane pixels only
      const glm::vec3 point = *planePoint(camera, x, y);
      if (std::max(std::abs(point.x), std::abs(point.z)) > 2.8f) continue;
      const float distance = rectangleDistance({point.x, point.z}, shadowLo, shadowHi);
      const glm::vec3 before(lit.image.at(x, y)), after(shadowed.image.at(x, y));
      ASSERT_GT(before.x, 0.0f);
      if (distance < -band) {
        EXPECT_EQ(after, glm::vec3(0.0f)) << "umbra pixel " << x << "," << y;
        ++dark;
      } else if (distance > band) {
        EXPECT_LT(glm::length(after - before), 1.0e-6f * glm::length(before))
            << "lit pixel " << x << "," << y;
        ++unchanged;
      } else if (after.x > 0.02f * before.x && after.x < 0.98f * before.x) {
        ++penumbra;
      }
      // Nowhere may the occluder add light or darken beyond the band.
      EXPECT_LE(after.x, before.x * (1.0f + 1.0e-6f));
    }
  }
  EXPECT_GT(dark, 20);
  EXPECT_GT(unchanged, 500);
  EXPECT_GT(penumbra, 4) << "the shadow edge should be filtered, not hard";
  writeTestImageOnFailure("shadowed", shadowed.image);
}

TEST_F(ShadowTest, PointLightCubeShadowDarkensBelowTheOccluder) {
  scene::Scene scene = planeScene(6.0f, glm::vec3(0.7f));
  scene.lights.push_back(pointLight({0.0f, 3.0f, 0.0f}, 10.0f));
  addBox(scene, {0.0f, 1.5f, 0.0f}, {0.3f, 0.05f, 0.3f}, glm::vec3(0.5f));
  // Seen from the side so the plane under the box is visible.
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.6f, 4.0f);
  camera.target = glm::vec3(0.0f, 0.0f, 0.0f);
  camera.yfovDegrees = 50.0f;
  const RenderedFrame frame = render(scene, camera);

  // The plane's point below the box centre is in the umbra (the shadow spans
  // |x|, |z| < 0.3 * 3 / 1.45 = 0.62); a point at x = 1.5 is lit.
  glm::vec2 umbra, litPixel;
  ASSERT_TRUE(scene::projectToPixel(camera, kSize, kSize, glm::vec3(0.0f), umbra));
  ASSERT_TRUE(scene::projectToPixel(camera, kSize, kSize, glm::vec3(1.5f, 0.0f, 0.0f), litPixel));
  const uint32_t ux = uint32_t(umbra.x), uy = uint32_t(umbra.y);
  const uint32_t lx = uint32_t(litPixel.x), ly = uint32_t(litPixel.y);
  ASSERT_EQ(frame.instanceIds[uy * kSize + ux], 1u);
  ASSERT_EQ(frame.instanceIds[ly * kSize + lx], 1u);
  EXPECT_EQ(glm::vec3(frame.image.at(ux, uy)), glm::vec3(0.0f));
  EXPECT_GT(frame.image.at(lx, ly).x, 0.05f);
  writeTestImageOnFailure("radiance", frame.image);
}

}  // namespace
}  // namespace spec::render::testing

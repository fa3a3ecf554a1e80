// The instance-id attachment, the camera convention and face culling: known
// world points land on the predicted pixels with the right ids, and a closed
// box shows its lit outer top face (not its inside).
#include <cmath>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "tests/render/render_fixture.h"
#include "tests/support/test_output.h"

namespace spec::render::testing {
namespace {

using InstanceIdTest = RenderTest;

glm::uvec2 pixelOf(const scene::Camera& camera, glm::vec3 point) {
  glm::vec2 pixel;
  EXPECT_TRUE(scene::projectToPixel(camera, kSize, kSize, point, pixel));
  return glm::uvec2(pixel);
}

TEST_F(InstanceIdTest, IdsNameTheVisibleInstanceAtKnownPixels) {
  const glm::vec3 boxColor(0.2f, 0.5f, 0.9f);
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.7f));
  const float lux = 2.0f;
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, lux));
  // Box 1 at +X, box 2 at -Z (the top of the image).
  const uint32_t right = addBox(scene, {1.2f, 0.25f, 0.0f}, glm::vec3(0.25f), boxColor);
  const uint32_t top = addBox(scene, {0.0f, 0.25f, -1.2f}, glm::vec3(0.25f), boxColor);
  const scene::Camera camera = topCamera(6.0f, 60.0f);
  const RenderedFrame frame = render(scene, camera);
  auto id = [&](glm::uvec2 p) { return frame.instanceIds[p.y * kSize + p.x]; };

  const glm::uvec2 rightTop = pixelOf(camera, {1.2f, 0.5f, 0.0f});
  const glm::uvec2 topTop = pixelOf(camera, {0.0f, 0.5f, -1.2f});
  EXPECT_GT(rightTop.x, kSize / 2 + 8);  // +X is image right
  EXPECT_LT(topTop.y, kSize / 2 - 8);    // -Z is image top
  EXPECT_EQ(id(rightTop), right + 1);
  EXPECT_EQ(id(topTop), top + 1);
  EXPECT_EQ(id(pixelOf(camera, {-1.0f, 0.0f, 1.0f})), 1u);  // the plane
  EXPECT_EQ(id({0, 0}), 0u);                                 // background beyond the plane
  EXPECT_EQ(frame.image.at(0, 0), glm::vec4(0.0f));

  // The outer top face, lit head-on: not black (a culled-wrong box would show
  // its inside, facing away from the light).
  const float expected = lux * (boxColor.z / 3.14159265f + 0.01f / 3.14159265f);
  EXPECT_NEAR(frame.image.at(rightTop.x, rightTop.y).z, expected, 0.02f * expected);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(InstanceIdTest, MirroredBoxLooksLikeTheOriginal) {
  // A box mirrored by scale(-1, 1, 1) is the same box: its faces must still
  // be culled correctly and shaded from the outside.
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.7f));
  scene.lights.push_back(directionalLight({0.3f, -1.0f, 0.2f}, 2.0f));
  addBox(scene, {0.0f, 0.25f, 0.0f}, glm::vec3(0.4f, 0.25f, 0.3f), glm::vec3(0.6f, 0.3f, 0.2f));
  const scene::Camera camera = topCamera(4.0f, 50.0f);
  const RenderedFrame original = render(scene, camera);
  scene.instances[1].transform[0] = glm::vec4(-1.0f, 0.0f, 0.0f, 0.0f);
  const RenderedFrame mirrored = render(scene, camera);
  float worst = 0.0f;
  for (size_t i = 0; i < original.image.pixels.size(); ++i)
    worst = std::max(worst, glm::length(original.image.pixels[i] - mirrored.image.pixels[i]));
  EXPECT_LT(worst, 1.0e-4f);
  EXPECT_EQ(original.instanceIds, mirrored.instanceIds);
  writeTestImageOnFailure("mirrored", mirrored.image);
}

TEST_F(InstanceIdTest, BackOfAnOpenPlaneIsShadedWithItsFlippedNormal) {
  // Seen from below, the plane's back face is drawn (open meshes are
  // two-sided) and lit by a light below it, as the reference shades it.
  scene::Scene scene = planeScene(4.0f, glm::vec3(0.7f));
  scene.lights.push_back(directionalLight({0.0f, 1.0f, 0.0f}, 2.0f));
  scene::Camera camera = topCamera(3.0f, 40.0f);
  camera.eye = glm::vec3(0.0f, -3.0f, 0.0f);
  const RenderedFrame frame = render(scene, camera);
  EXPECT_EQ(frame.instanceIds[(kSize / 2) * kSize + kSize / 2], 1u);
  const float expected = 2.0f * (0.7f / 3.14159265f + 0.01f / 3.14159265f);
  EXPECT_NEAR(frame.image.at(kSize / 2, kSize / 2).x, expected, 0.01f * expected);
}

}  // namespace
}  // namespace spec::render::testing

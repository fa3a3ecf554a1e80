// The reference at the edges of float's range (hardening issue, items 3 and
// 8): a scene shrunk to a mirror of radius 1e-4 keeps the shadows and
// reflections of its unit-size original (the ray offset follows the scene's
// size), and a camera or geometry beyond what Embree can trace is one clear
// error instead of an Embree assertion that aborts the process.
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/reference/reference_renderer.h"
#include "test_scenes.h"

namespace spec::reference {
namespace {

constexpr uint32_t kSize = 96;

// A mirror sphere of radius `scale` hovering over a diffuse floor, a diffuse
// box beside it, a point light above: everything scaled by `scale`, the
// light's intensity by scale^2 so the radiance is the same at every scale.
scene::Scene shadowScene(float scale, scene::Camera& camera) {
  scene::Scene scene;
  test::addInstance(scene, test::makeQuad(glm::vec3(0.0f), {1, 0, 0}, {0, 0, -1}, 4.0f * scale, 4.0f * scale),
                    test::diffuseMaterial(glm::vec3(0.7f)));
  test::addInstance(scene, test::makeOctahedron(scale), test::mirrorMaterial(glm::vec3(0.9f)),
                    glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.3f, 0.0f) * scale), scene::ReflectorShape::Sphere);
  test::addInstance(scene, test::makeBox(glm::vec3(0.4f * scale)), test::diffuseMaterial({0.8f, 0.2f, 0.1f}),
                    glm::translate(glm::mat4(1.0f), glm::vec3(1.6f, 0.4f, 0.3f) * scale));
  scene.lights.push_back(test::pointLight(glm::vec3(0.3f, 4.0f, 0.2f) * scale, 30.0f * scale * scale));
  camera = test::lookAt(glm::vec3(0.0f, 2.5f, 5.0f) * scale, glm::vec3(0.3f, 0.6f, 0.0f) * scale, 45.0f);
  camera.znear = 0.01f * scale;
  camera.zfar = 100.0f * scale;
  return scene;
}

ReferenceResult render(const scene::Scene& scene, const scene::Camera& camera) {
  ReferenceOptions options;
  options.width = kSize;
  options.height = kSize;
  options.progress = false;
  options.shadowedLights = true;
  options.threads = 1;
  return renderReference(scene, camera, options);
}

size_t shadowedPixels(const ReferenceResult& result) {
  size_t count = 0;
  for (uint32_t bits : result.shadowedLights) count += bits != 0;
  return count;
}

TEST(ReferenceNumericRange, ShrunkenSceneKeepsItsShadowsAndReflections) {
  scene::Camera unitCamera, tinyCamera;
  const ReferenceResult unit = render(shadowScene(1.0f, unitCamera), unitCamera);
  const ReferenceResult tiny = render(shadowScene(1e-4f, tinyCamera), tinyCamera);
  const size_t unitShadow = shadowedPixels(unit), tinyShadow = shadowedPixels(tiny);
  std::printf("shadowed pixels: unit scene %zu, scaled by 1e-4 %zu\n", unitShadow, tinyShadow);
  // Before the offset followed the scene's size it was 1e-4 absolute, the
  // tiny mirror's radius: shadow rays started beyond thin occluders (measured:
  // 787 shadowed pixels of the original's 1537, 1320 pixels more than 2% off).
  ASSERT_GT(unitShadow, 200u);
  EXPECT_NEAR(double(tinyShadow), double(unitShadow), 0.02 * double(unitShadow))
      << "unit scene " << unitShadow << " shadowed pixels, scaled by 1e-4 " << tinyShadow;
  // Same radiance pixel by pixel, reflections included, but for the pixels
  // where float rounding puts a ray on the other side of an edge.
  size_t differing = 0;
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x)
      differing += glm::length(glm::vec3(unit.image.at(x, y)) - glm::vec3(tiny.image.at(x, y))) >
                   0.02f * (glm::length(glm::vec3(unit.image.at(x, y))) + 0.01f);
  std::printf("pixels differing by more than 2%%: %zu of %u\n", differing, kSize * kSize);
  EXPECT_LT(differing, size_t(kSize) * kSize / 100);
}

std::string errorOf(const scene::Scene& scene, const scene::Camera& camera) {
  try {
    render(scene, camera);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(ReferenceNumericRange, CameraBeyondEmbreesRangeIsOneClearError) {
  scene::Camera camera;
  const scene::Scene scene = shadowScene(1.0f, camera);
  // Before: Embree's ray.valid() assertion aborted the process.
  camera.eye += glm::vec3(1e38f, 0.0f, 0.0f);
  camera.target += glm::vec3(1e38f, 0.0f, 0.0f);
  const std::string error = errorOf(scene, camera);
  EXPECT_NE(error.find("camera"), std::string::npos) << error;
  EXPECT_NE(error.find("1e+38"), std::string::npos) << error;
  EXPECT_NE(error.find("beyond the reference's range"), std::string::npos) << error;
}

TEST(ReferenceNumericRange, GeometryBeyondEmbreesRangeIsOneClearError) {
  scene::Camera camera;
  scene::Scene scene = shadowScene(1.0f, camera);
  // A reflected ray could hit it there and start a shadow ray Embree refuses.
  scene.meshes[scene.instances[2].mesh].vertices[0].position.x = 3.4e38f;
  const std::string error = errorOf(scene, camera);
  EXPECT_NE(error.find("instance 2"), std::string::npos) << error;
  EXPECT_NE(error.find("vertex 0"), std::string::npos) << error;
  EXPECT_NE(error.find("coordinate range"), std::string::npos) << error;
}

}  // namespace
}  // namespace spec::reference

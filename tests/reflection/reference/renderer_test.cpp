// The renderer's contract beyond the known answers: results independent of the
// thread count, instance ids, texture sampling, and one clear error line for
// bad input.
#include <cmath>
#include <cstring>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/reference/embree_device.h"
#include "reflection/reference/reference_renderer.h"
#include "reflection/reference/texture_sampler.h"
#include "test_scenes.h"

namespace spec::reference {
namespace {

// A small scene that exercises every path: a textured plane, a mirror sphere,
// a diffuse box, and point, spot and directional lights.
scene::Scene busyScene() {
  scene::Scene scene;
  scene::Texture checker;
  checker.name = "checker";
  checker.width = 4;
  checker.height = 4;
  for (uint32_t i = 0; i < 16; ++i) {
    const bool dark = ((i % 4) + (i / 4)) % 2 == 0;
    const uint8_t value = dark ? 40 : 220;
    checker.rgba8.insert(checker.rgba8.end(), {value, uint8_t(255 - value), 128, 255});
  }
  scene.textures.push_back(checker);
  scene::Material floor = test::diffuseMaterial({1.0f, 1.0f, 1.0f});
  floor.baseColorTexture = 0;
  floor.roughness = 0.6f;
  test::addInstance(scene, test::makeQuad({0, 0, 0}, {1, 0, 0}, {0, 0, -1}, 3.0f, 3.0f), floor);
  test::addInstance(scene, test::makeOctahedron(0.8f), test::mirrorMaterial({0.95f, 0.9f, 0.8f}),
                    glm::translate(glm::mat4(1.0f), {0.0f, 0.9f, 0.0f}), scene::ReflectorShape::Sphere);
  test::addInstance(scene, test::makeBox({0.3f, 0.3f, 0.3f}), test::diffuseMaterial({0.8f, 0.2f, 0.1f}),
                    glm::translate(glm::mat4(1.0f), {1.2f, 0.3f, 0.4f}));
  scene.lights.push_back(test::pointLight({1.0f, 3.0f, 1.0f}, 15.0f));
  scene::Light spot = test::pointLight({-1.5f, 2.5f, 1.0f}, 30.0f, {0.6f, 0.7f, 1.0f});
  spot.type = scene::LightType::Spot;
  spot.direction = glm::normalize(glm::vec3(1.5f, -2.5f, -1.0f));
  spot.innerConeAngle = 0.2f;
  spot.outerConeAngle = 0.5f;
  scene.lights.push_back(spot);
  scene::Light sun;
  sun.type = scene::LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.2f));
  sun.intensity = 1.5f;
  scene.lights.push_back(sun);
  return scene;
}

ReferenceOptions options(uint32_t width, uint32_t height, int threads) {
  ReferenceOptions result;
  result.width = width;
  result.height = height;
  result.threads = threads;
  result.bounces = 2;
  result.progress = false;
  result.instanceIds = true;
  return result;
}

TEST(ReferenceRenderer, OneAndTwoThreadsGiveBitIdenticalImages) {
  const scene::Scene scene = busyScene();
  const scene::Camera camera = test::lookAt({0.5f, 2.0f, 4.0f}, {0.0f, 0.5f, 0.0f});
  const ReferenceResult one = renderReference(scene, camera, options(80, 60, 1));
  const ReferenceResult two = renderReference(scene, camera, options(80, 60, 2));
  ASSERT_EQ(one.image.pixels.size(), two.image.pixels.size());
  const size_t bytes = one.image.pixels.size() * sizeof(glm::vec4);
  EXPECT_EQ(std::memcmp(one.image.pixels.data(), two.image.pixels.data(), bytes), 0);
  EXPECT_EQ(one.instanceIds, two.instanceIds);
  // The scene is not trivially black: every instance is seen, lit somewhere.
  for (uint32_t id = 1; id <= 3; ++id) {
    EXPECT_NE(std::find(one.instanceIds.begin(), one.instanceIds.end(), id), one.instanceIds.end()) << id;
  }
  float brightest = 0.0f;
  for (const glm::vec4& p : one.image.pixels) {
    ASSERT_TRUE(std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b));
    brightest = std::max(brightest, p.g);
  }
  EXPECT_GT(brightest, 0.1f);
  EXPECT_GE(one.renderMilliseconds, 0.0);
  EXPECT_GE(one.buildMilliseconds, 0.0);
}

TEST(ReferenceRenderer, InstanceIdsAreEmptyUnlessAsked) {
  ReferenceOptions plain = options(16, 16, 1);
  plain.instanceIds = false;
  const ReferenceResult result = renderReference(busyScene(), test::lookAt({0, 2, 4}, {0, 0.5f, 0}), plain);
  EXPECT_TRUE(result.instanceIds.empty());
  EXPECT_EQ(result.image.pixels.size(), 256u);
}

TEST(ReferenceRenderer, EmptySceneAndEmptyMeshRenderBlack) {
  const scene::Camera camera = test::lookAt({0, 0, 3}, {0, 0, 0});
  const ReferenceResult empty = renderReference(scene::Scene{}, camera, options(8, 8, 2));
  scene::Scene emptyMesh;
  test::addInstance(emptyMesh, scene::Mesh{}, test::diffuseMaterial({1, 1, 1}));
  emptyMesh.lights.push_back(test::pointLight({0, 1, 1}, 5.0f));
  const ReferenceResult nothing = renderReference(emptyMesh, camera, options(8, 8, 2));
  for (const ReferenceResult* result : {&empty, &nothing}) {
    for (const glm::vec4& p : result->image.pixels) EXPECT_EQ(p, glm::vec4(0.0f));
    for (uint32_t id : result->instanceIds) EXPECT_EQ(id, 0u);
  }
}

TEST(ReferenceTexture, BilinearRepeatOnDecodedTexels) {
  scene::Texture texture;
  texture.width = 2;
  texture.height = 1;
  texture.rgba8 = {0, 0, 0, 0, 255, 188, 255, 255};
  auto decode = [](double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); };
  // Texel centres return the decoded texel.
  glm::vec4 c = sampleBaseColor(texture, {0.75f, 0.5f});
  EXPECT_NEAR(c.r, 1.0, 1e-6);
  EXPECT_NEAR(c.g, decode(188.0 / 255.0), 1e-6);
  EXPECT_NEAR(c.a, 1.0, 1e-6);
  // Halfway filters the decoded values (not the encoded ones).
  c = sampleBaseColor(texture, {0.5f, 0.5f});
  EXPECT_NEAR(c.g, 0.5 * decode(188.0 / 255.0), 1e-6);
  EXPECT_NEAR(c.a, 0.5, 1e-6);
  // u = 0 lies between the last and the first texel under repeat; u = 1.25 is u = 0.25.
  c = sampleBaseColor(texture, {0.0f, 0.5f});
  EXPECT_NEAR(c.r, 0.5, 1e-6);
  c = sampleBaseColor(texture, {1.25f, 0.5f});
  EXPECT_NEAR(c.r, 0.0, 1e-6);
  c = sampleBaseColor(texture, {-0.25f, 3.5f});
  EXPECT_NEAR(c.r, 1.0, 1e-6);
}

// Expects a one-line spec::Error starting with "<input>: " and containing `problem`.
template <typename Fn>
void expectError(const std::string& input, const std::string& problem, Fn fn) {
  try {
    fn();
    ADD_FAILURE() << "expected spec::Error naming " << input;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(input + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ReferenceRenderer, BadInputIsOneClearError) {
  const scene::Camera camera = test::lookAt({0, 2, 4}, {0, 0.5f, 0});
  const float nan = std::numeric_limits<float>::quiet_NaN();

  expectError("reference options", "empty", [&] { renderReference(busyScene(), camera, options(0, 16, 1)); });
  ReferenceOptions negative = options(16, 16, 1);
  negative.bounces = -1;
  expectError("reference options", "bounces -1", [&] { renderReference(busyScene(), camera, negative); });

  scene::Scene nanVertex = busyScene();
  nanVertex.meshes[2].vertices[5].position.y = nan;
  expectError("instance 2 'box 2'", "vertex 5 of mesh 2 has a non-finite position",
              [&] { renderReference(nanVertex, camera, options(16, 16, 1)); });

  scene::Scene badIndex = busyScene();
  badIndex.meshes[0].indices[4] = 99;
  expectError("instance 0 'quad 0'", "index 4 = 99 out of range (4 vertices)",
              [&] { renderReference(badIndex, camera, options(16, 16, 1)); });

  scene::Scene badMaterial = busyScene();
  badMaterial.instances[1].material = 7;
  expectError("instance 1 'octahedron 1'", "material 7 out of range (3 materials)",
              [&] { renderReference(badMaterial, camera, options(16, 16, 1)); });

  scene::Scene badTexture = busyScene();
  badTexture.textures[0].rgba8.pop_back();
  expectError("texture 0 'checker'", "does not match its 63 bytes",
              [&] { renderReference(badTexture, camera, options(16, 16, 1)); });

  scene::Scene badLight = busyScene();
  badLight.lights[0].intensity = nan;
  expectError("light 0 'point'", "non-finite",
              [&] { renderReference(badLight, camera, options(16, 16, 1)); });

  scene::Scene singular = busyScene();
  singular.instances[2].transform = glm::scale(glm::mat4(1.0f), {1.0f, 0.0f, 1.0f});
  expectError("instance 2 'box 2'", "singular",
              [&] { renderReference(singular, camera, options(16, 16, 1)); });

  scene::Camera blind = camera;
  blind.target = blind.eye;
  expectError("camera", "eye and target coincide",
              [&] { renderReference(busyScene(), blind, options(16, 16, 1)); });
}

TEST(ReferenceEmbreeDevice, DeviceErrorsBecomeOneErrorLine) {
  const EmbreeDevice device(1);
  EXPECT_NO_THROW(device.check("nothing yet"));
  // An invalid geometry type: Embree reports it through the error callback.
  RTCGeometry geometry = rtcNewGeometry(device.handle(), RTCGeometryType(999));
  EXPECT_EQ(geometry, nullptr);
  expectError("embree", "making a geometry: unknown error (invalid geometry type)",
              [&] { device.check("making a geometry"); });
  EXPECT_NO_THROW(device.check("after the report"));  // reported once
}

}  // namespace
}  // namespace spec::reference

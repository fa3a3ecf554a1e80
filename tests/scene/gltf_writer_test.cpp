#include "engine/scene/gltf_writer.h"

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/gltf_loader.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_stats.h"
#include "tests/scene/gltf_test_files.h"

namespace spec::scene {
namespace {

void expectSameMatrix(const glm::mat4& a, const glm::mat4& b) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-5f);
}

class GltfRoundTrip : public ::testing::TestWithParam<GltfContainer> {};

std::string containerName(const ::testing::TestParamInfo<GltfContainer>& info) {
  static const char* names[] = {"EmbeddedBuffer", "ExternalBuffer", "Binary"};
  return names[int(info.param)];
}

TEST_P(GltfRoundTrip, BuiltinSceneLoadsBackTheSame) {
  const Scene original = makeBuiltinScene();
  const char* names[] = {"embedded.gltf", "external.gltf", "binary.glb"};
  const std::string path = (checks::testFolder() / names[int(GetParam())]).string();
  writeGltf(original, path, GetParam());
  const Scene loaded = loadGltf(path);

  const SceneStats a = computeStats(original), b = computeStats(loaded);
  EXPECT_EQ(a.instances, b.instances);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.reflectors, b.reflectors);
  ASSERT_EQ(original.instances.size(), loaded.instances.size());
  for (size_t i = 0; i < original.instances.size(); ++i) {
    const Instance& x = original.instances[i];
    const Instance& y = loaded.instances[i];
    EXPECT_EQ(x.name, y.name);
    expectSameMatrix(x.transform, y.transform);
    EXPECT_EQ(loaded.materials[y.material].name, original.materials[x.material].name);
    EXPECT_FLOAT_EQ(loaded.materials[y.material].roughness, original.materials[x.material].roughness);
    ASSERT_EQ(bool(x.reflector), bool(y.reflector)) << x.name;
    if (x.reflector) {
      EXPECT_EQ(x.reflector->shape, y.reflector->shape);
      EXPECT_NEAR(glm::length(*x.reflector->center - *y.reflector->center), 0.0f, 1e-6f);
    }
    const Mesh& mx = original.meshes[x.mesh];
    const Mesh& my = loaded.meshes[y.mesh];
    ASSERT_EQ(mx.vertices.size(), my.vertices.size());
    EXPECT_EQ(mx.indices, my.indices);
    EXPECT_EQ(mx.vertices.back().position, my.vertices.back().position);
    EXPECT_EQ(mx.vertices.back().normal, my.vertices.back().normal);
  }
  ASSERT_EQ(original.cameras.size(), loaded.cameras.size());
  for (size_t i = 0; i < original.cameras.size(); ++i) {
    const Camera& x = original.cameras[i];
    const Camera& y = loaded.cameras[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_NEAR(glm::length(x.eye - y.eye), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(glm::normalize(x.target - x.eye) - (y.target - y.eye)), 0.0f, 1e-5f);
    EXPECT_NEAR(x.yfovDegrees, y.yfovDegrees, 1e-4f);
    EXPECT_FLOAT_EQ(x.zfar, y.zfar);
  }
  ASSERT_EQ(original.lights.size(), loaded.lights.size());
  for (size_t i = 0; i < original.lights.size(); ++i) {
    const Light& x = original.lights[i];
    const Light& y = loaded.lights[i];
    EXPECT_EQ(x.type, y.type);
    EXPECT_NEAR(glm::length(x.position - y.position), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::length(x.direction - y.direction), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(x.intensity, y.intensity);
    EXPECT_FLOAT_EQ(x.outerConeAngle, y.outerConeAngle);
  }
}

INSTANTIATE_TEST_SUITE_P(Containers, GltfRoundTrip,
                         ::testing::Values(GltfContainer::EmbeddedBuffer, GltfContainer::ExternalBuffer,
                                           GltfContainer::Binary),
                         containerName);

TEST(GltfWriter, SphereReflectorSurvivesAsNodeExtras) {
  const std::string path = (checks::testFolder() / "mirror_sphere.gltf").string();
  writeGltf(makeMirrorSphereScene(0.5f, {1.0f, 2.0f, 3.0f}), path, GltfContainer::EmbeddedBuffer);
  const Scene loaded = loadGltf(path);
  ASSERT_EQ(computeStats(loaded).reflectors, 1u);
  for (const Instance& instance : loaded.instances) {
    if (!instance.reflector) continue;
    EXPECT_EQ(instance.reflector->shape, ReflectorShape::Sphere);
    ASSERT_TRUE(instance.reflector->center);
    EXPECT_EQ(*instance.reflector->center, glm::vec3(1.0f, 2.0f, 3.0f));
  }
}

TEST(GltfWriter, BaseColorTextureIsDecodedToRgba8) {
  Scene scene;
  scene.meshes.push_back(makeBox(glm::vec3(1.0f)));
  Texture texture;
  texture.name = "checker";
  texture.width = 2;
  texture.height = 2;
  texture.rgba8 = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40};
  scene.textures.push_back(texture);
  Material material;
  material.name = "textured";
  material.baseColorTexture = 0;
  scene.materials.push_back(material);
  scene.instances.push_back({"box", 0, 0, glm::mat4(1.0f), std::nullopt});
  const std::string path = (checks::testFolder() / "textured.glb").string();
  writeGltf(scene, path, GltfContainer::Binary);
  const Scene loaded = loadGltf(path);
  ASSERT_EQ(loaded.textures.size(), 1u);
  EXPECT_EQ(loaded.textures[0].width, 2u);
  EXPECT_EQ(loaded.textures[0].height, 2u);
  EXPECT_EQ(loaded.textures[0].rgba8, texture.rgba8);
  EXPECT_EQ(loaded.materials.at(loaded.instances.at(0).material).baseColorTexture, 0);
}

TEST(GltfWriter, UnwritablePathIsAnError) {
  const std::string path = (checks::testFolder() / "no such folder" / "x.gltf").string();
  EXPECT_THROW(writeGltf(makeMirrorSphereScene(), path, GltfContainer::EmbeddedBuffer), Error);
}

}  // namespace
}  // namespace spec::scene

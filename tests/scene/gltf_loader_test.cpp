#include "engine/scene/gltf_loader.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/scene/gltf_test_files.h"

namespace spec::scene {
namespace {

using checks::kFloat;
using checks::kUnsignedByte;
using checks::kUnsignedInt;
using checks::kUnsignedShort;
using checks::TestGltf;
using nlohmann::json;

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// A quad in the XZ plane: positions, normals, UVs and indices of the given type.
TestGltf quadFile(int indexType, int uvType) {
  TestGltf file;
  const int position = file.positions({0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0});
  const int normal = file.positions({0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0});
  int uv = -1;
  if (uvType == kFloat) uv = file.accessor(std::vector<float>{0, 0, 0, 1, 1, 1, 1, 0}, "VEC2", kFloat, 4);
  if (uvType == kUnsignedByte)
    uv = file.accessor(std::vector<uint8_t>{0, 0, 0, 255, 255, 255, 255, 0}, "VEC2", kUnsignedByte, 4, true);
  if (uvType == kUnsignedShort)
    uv = file.accessor(std::vector<uint16_t>{0, 0, 0, 65535, 65535, 65535, 65535, 0}, "VEC2", kUnsignedShort, 4,
                       true);
  int indices = -1;
  if (indexType == kUnsignedByte)
    indices = file.accessor(std::vector<uint8_t>{0, 1, 2, 0, 2, 3}, "SCALAR", indexType, 6);
  if (indexType == kUnsignedShort)
    indices = file.accessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, "SCALAR", indexType, 6);
  if (indexType == kUnsignedInt)
    indices = file.accessor(std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, "SCALAR", indexType, 6);
  file.json["materials"] = {{{"name", "red"},
                             {"pbrMetallicRoughness",
                              {{"baseColorFactor", {0.8, 0.1, 0.1, 1.0}},
                               {"metallicFactor", 0.25},
                               {"roughnessFactor", 0.5}}},
                             {"emissiveFactor", {0.1, 0.2, 0.3}}}};
  json primitive = {{"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}},
                    {"indices", indices},
                    {"material", 0}};
  file.node({{"name", "quad"}, {"mesh", file.mesh(primitive)}});
  return file;
}

void expectQuad(const Scene& scene) {
  ASSERT_EQ(scene.meshes.size(), 1u);
  ASSERT_EQ(scene.instances.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  expectNear(mesh.vertices[2].position, {1, 0, 1});
  expectNear(mesh.vertices[2].normal, {0, 1, 0});
  EXPECT_NEAR(mesh.vertices[2].uv.x, 1.0f, 1e-6f);
  EXPECT_NEAR(mesh.vertices[1].uv.y, 1.0f, 1e-6f);
  EXPECT_EQ(scene.instances[0].name, "quad");
  const Material& material = scene.materials.at(scene.instances[0].material);
  EXPECT_EQ(material.name, "red");
  EXPECT_FLOAT_EQ(material.baseColorFactor.r, 0.8f);
  EXPECT_FLOAT_EQ(material.metallic, 0.25f);
  EXPECT_FLOAT_EQ(material.roughness, 0.5f);
  expectNear(material.emissive, {0.1f, 0.2f, 0.3f});
  EXPECT_EQ(material.baseColorTexture, -1);
  EXPECT_FALSE(scene.instances[0].reflector);
}

TEST(GltfLoader, EmbeddedDataUriBuffer) {
  expectQuad(loadGltf(quadFile(kUnsignedShort, kFloat).writeEmbedded("quad.gltf")));
}

TEST(GltfLoader, ExternalBinBuffer) {
  expectQuad(loadGltf(quadFile(kUnsignedByte, kUnsignedByte).writeExternal("quad.gltf")));
}

TEST(GltfLoader, BinaryGlb) { expectQuad(loadGltf(quadFile(kUnsignedInt, kUnsignedShort).writeGlb("quad.glb"))); }

TEST(GltfLoader, HierarchyTransformsCompose) {
  TestGltf file;
  const int mesh = file.mesh({{"attributes", {{"POSITION", file.positions(checks::upTriangle())}}}});
  // parent: translate (1, 2, 3), rotate 90 degrees about +Y, scale 2; child: matrix translating +X by 1.
  const int child = file.node({{"mesh", mesh},
                               {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}},
                              false);
  const double s = std::sqrt(0.5);
  file.node({{"translation", {1, 2, 3}}, {"rotation", {0, s, 0, s}}, {"scale", {2, 2, 2}}, {"children", {child}}});
  const Scene scene = loadGltf(file.writeEmbedded("hierarchy.gltf"));
  ASSERT_EQ(scene.instances.size(), 1u);
  const glm::mat4& world = scene.instances[0].transform;
  // Child origin: parent * (1, 0, 0) = (1,2,3) + 2 * rotY90(1,0,0) = (1,2,3) + 2 * (0,0,-1).
  expectNear(glm::vec3(world * glm::vec4(0, 0, 0, 1)), {1, 2, 1});
  // Local +Z maps to +X scaled by 2.
  expectNear(glm::vec3(world * glm::vec4(0, 0, 1, 0)), {2, 0, 0});
}

TEST(GltfLoader, NormalsComputedAreaWeightedWhenAbsent) {
  TestGltf file;
  // Two triangles sharing vertex 0: a large one facing +Y and a small one facing +X.
  const int position = file.positions({0, 0, 0, 0, 0, 2, 2, 0, 0, 0, 0.1f, 0, 0, 0, 0.1f});
  const int indices = file.accessor(std::vector<uint16_t>{0, 1, 2, 0, 3, 4}, "SCALAR", kUnsignedShort, 6);
  file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}, {"indices", indices}})}});
  const Scene scene = loadGltf(file.writeEmbedded("no_normals.gltf"));
  const Mesh& mesh = scene.meshes.at(0);
  expectNear(mesh.vertices[1].normal, {0, 1, 0});
  expectNear(mesh.vertices[3].normal, {1, 0, 0});
  // Vertex 0: weights 4 (area 2, doubled) and 0.01: nearly +Y, a little +X.
  const glm::vec3 expected = glm::normalize(glm::vec3(0.01f, 4.0f, 0.0f));
  expectNear(mesh.vertices[0].normal, expected);
}

TEST(GltfLoader, MissingIndicesAreGenerated) {
  TestGltf file;
  file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", file.positions(checks::upTriangle())}}}})}});
  const Scene scene = loadGltf(file.writeEmbedded("no_indices.gltf"));
  EXPECT_EQ(scene.meshes.at(0).indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(scene.materials.at(scene.instances.at(0).material).name, "default");
}

// A strip and a fan over the same four points of the XZ plane become two
// triangles each, all counter-clockwise seen from +Y.
TEST(GltfLoader, StripsAndFansBecomeLists) {
  for (int mode : {5, 6}) {
    TestGltf file;
    const std::vector<float> strip = {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 1};
    const std::vector<float> fan = {0, 0, 0, 0, 0, 1, 1, 0, 1, 1, 0, 0};
    const int position = file.positions(mode == 5 ? strip : fan);
    file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}, {"mode", mode}})}});
    const Scene scene = loadGltf(file.writeEmbedded("mode.gltf"));
    const Mesh& mesh = scene.meshes.at(0);
    ASSERT_EQ(mesh.indices.size(), 6u) << "mode " << mode;
    for (size_t t = 0; t < 2; ++t) {
      const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
      const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
      const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
      EXPECT_GT(glm::cross(b - a, c - a).y, 0.0f) << "mode " << mode << " triangle " << t;
    }
  }
}

TEST(GltfLoader, PerspectiveCameras) {
  TestGltf file;
  file.json["cameras"] = {{{"name", "front"}, {"type", "perspective"},
                           {"perspective", {{"yfov", 0.5}, {"znear", 0.1}, {"zfar", 50.0}}}},
                          {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.2}}}},
                          {{"type", "orthographic"},
                           {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}}};
  file.node({{"camera", 0}, {"translation", {0, 1, 5}}});
  const double s = std::sqrt(0.5);  // turned 90 degrees about +Y: looks along -X
  file.node({{"name", "side node"}, {"camera", 1}, {"rotation", {0, s, 0, s}}});
  file.node({{"camera", 2}});
  const Scene scene = loadGltf(file.writeEmbedded("cameras.gltf"));
  ASSERT_EQ(scene.cameras.size(), 2u);  // the orthographic camera is not kept
  const Camera& front = scene.cameras[0];
  EXPECT_EQ(front.name, "front");
  expectNear(front.eye, {0, 1, 5});
  expectNear(glm::normalize(front.target - front.eye), {0, 0, -1});
  expectNear(front.up, {0, 1, 0});
  EXPECT_NEAR(front.yfovDegrees, 0.5f * 180.0f / float(M_PI), 1e-4f);
  EXPECT_FLOAT_EQ(front.znear, 0.1f);
  EXPECT_FLOAT_EQ(front.zfar, 50.0f);
  const Camera& side = scene.cameras[1];
  EXPECT_EQ(side.name, "side node");
  expectNear(glm::normalize(side.target - side.eye), {-1, 0, 0});
  EXPECT_TRUE(std::isfinite(side.zfar));
  EXPECT_GE(side.zfar, 1000.0f);  // infinite far plane made finite and far
}

TEST(GltfLoader, PunctualLightsOfAllThreeTypes) {
  TestGltf file;
  file.json["extensionsUsed"] = {"KHR_lights_punctual"};
  file.json["extensions"]["KHR_lights_punctual"]["lights"] = {
      {{"name", "bulb"}, {"type", "point"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 20.0}, {"range", 8.0}},
      {{"name", "sun"}, {"type", "directional"}, {"intensity", 3.0}},
      {{"name", "spot"}, {"type", "spot"}, {"intensity", 50.0},
       {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.6}}}}};
  auto lightNode = [](int light) { return json{{"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}}; };
  json bulb = lightNode(0);
  bulb["translation"] = {1, 2, 3};
  file.node(bulb);
  json sun = lightNode(1);
  const double s = std::sqrt(0.5);
  sun["rotation"] = {-s, 0, 0, s};  // -90 degrees about X: -Z turns to -Y
  file.node(sun);
  json spot = lightNode(2);
  spot["matrix"] = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 4, 5, 6, 1};  // local -Z to world -X
  file.node(spot);
  const Scene scene = loadGltf(file.writeEmbedded("lights.gltf"));
  ASSERT_EQ(scene.lights.size(), 3u);
  const Light& point = scene.lights[0];
  EXPECT_EQ(point.type, LightType::Point);
  expectNear(point.position, {1, 2, 3});
  expectNear(point.color, {1.0f, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(point.intensity, 20.0f);
  EXPECT_FLOAT_EQ(point.range, 8.0f);
  const Light& directional = scene.lights[1];
  EXPECT_EQ(directional.type, LightType::Directional);
  expectNear(directional.direction, {0, -1, 0});
  expectNear(directional.color, {1, 1, 1});
  const Light& spotLight = scene.lights[2];
  EXPECT_EQ(spotLight.type, LightType::Spot);
  expectNear(spotLight.position, {4, 5, 6});
  expectNear(spotLight.direction, {-1, 0, 0});
  EXPECT_FLOAT_EQ(spotLight.innerConeAngle, 0.2f);
  EXPECT_FLOAT_EQ(spotLight.outerConeAngle, 0.6f);
}

TEST(GltfLoader, ReflectorsFromExtrasAndMirrorMaterials) {
  TestGltf file;
  const int position = file.positions(checks::upTriangle());
  auto material = [](const char* name, double roughness) {
    return json{{"name", name}, {"pbrMetallicRoughness", {{"metallicFactor", 1.0}, {"roughnessFactor", roughness}}}};
  };
  file.json["materials"] = {material("mirror", 0.0), material("rough", 0.3)};
  const int mirrorMesh = file.mesh({{"attributes", {{"POSITION", position}}}, {"material", 0}});
  const int roughMesh = file.mesh({{"attributes", {{"POSITION", position}}}, {"material", 1}});
  file.node({{"name", "by material"}, {"mesh", mirrorMesh}});
  file.node({{"name", "by extras"}, {"mesh", roughMesh},
             {"extras", {{"reflector", {{"shape", "sphere"}, {"center", {1, 2, 3}}}}}}});
  file.node({{"name", "ellipsoid"}, {"mesh", roughMesh}, {"extras", {{"reflector", {{"shape", "ellipsoid"}}}}}});
  file.node({{"name", "default shape"}, {"mesh", roughMesh}, {"extras", {{"reflector", json::object()}}}});
  file.node({{"name", "plain"}, {"mesh", roughMesh}, {"extras", {{"note", "not a reflector"}}}});
  const Scene scene = loadGltf(file.writeEmbedded("reflectors.gltf"));
  ASSERT_EQ(scene.instances.size(), 5u);
  ASSERT_TRUE(scene.instances[0].reflector);
  EXPECT_EQ(scene.instances[0].reflector->shape, ReflectorShape::Mesh);
  EXPECT_FALSE(scene.instances[0].reflector->center);
  ASSERT_TRUE(scene.instances[1].reflector);
  EXPECT_EQ(scene.instances[1].reflector->shape, ReflectorShape::Sphere);
  ASSERT_TRUE(scene.instances[1].reflector->center);
  expectNear(*scene.instances[1].reflector->center, {1, 2, 3});
  ASSERT_TRUE(scene.instances[2].reflector);
  EXPECT_EQ(scene.instances[2].reflector->shape, ReflectorShape::Ellipsoid);
  ASSERT_TRUE(scene.instances[3].reflector);
  EXPECT_EQ(scene.instances[3].reflector->shape, ReflectorShape::Mesh);
  EXPECT_FALSE(scene.instances[4].reflector);
  EXPECT_EQ(scene.meshes.size(), 2u);  // primitives shared by several nodes are converted once
}

TEST(GltfLoader, SceneWithoutScenesUsesAllRootNodes) {
  TestGltf file;
  const int mesh = file.mesh({{"attributes", {{"POSITION", file.positions(checks::upTriangle())}}}});
  const int child = file.node({{"mesh", mesh}}, false);
  file.node({{"mesh", mesh}, {"children", {child}}});
  file.node({{"mesh", mesh}});
  file.json.erase("scenes");
  file.json.erase("scene");
  const Scene scene = loadGltf(file.writeEmbedded("no_scenes.gltf"));
  EXPECT_EQ(scene.instances.size(), 3u);
}

}  // namespace
}  // namespace spec::scene

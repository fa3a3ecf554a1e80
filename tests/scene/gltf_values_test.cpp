// Values a hostile file picks at the edges: NaN and infinity in the binary
// data, doubles beyond float's range in the JSON, and sparse accessors.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "tests/scene/gltf_error_checks.h"

namespace spec::scene {
namespace {

using checks::expectLoadError;
using checks::kFloat;
using checks::TestGltf;
using checks::triangle;
using nlohmann::json;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(GltfValues, NonFiniteNormalsAndTexcoordsAreRefused) {
  for (float bad : {kNaN, kInf}) {
    TestGltf file = triangle();
    const int normal = file.accessor(std::vector<float>{0, 1, 0, 0, bad, 0, 0, 1, 0}, "VEC3", kFloat, 3);
    file.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = normal;
    expectLoadError(file.writeEmbedded("normal.gltf"), "mesh 0 primitive 0: NORMAL of vertex 1 is not finite");
    file = triangle();
    const int uv = file.accessor(std::vector<float>{0, 0, 1, 0, 0, bad}, "VEC2", kFloat, 3);
    file.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
    expectLoadError(file.writeEmbedded("uv.gltf"), "mesh 0 primitive 0: TEXCOORD_0 of vertex 2 is not finite");
  }
}

TEST(GltfValues, DoublesBeyondFloatAreRefused) {
  // 1e300 is a finite double; as a float it is infinite (and the conversion undefined).
  TestGltf file = triangle();
  file.json["nodes"][0]["translation"] = {1e300, 0, 0};
  expectLoadError(file.writeEmbedded("translation.gltf"), "node 0: translation is not finite as a 32-bit float");
  file = triangle();
  file.json["nodes"][0]["extras"] = {{"reflector", {{"center", {0, 1e300, 0}}}}};
  expectLoadError(file.writeEmbedded("center.gltf"), "is not an array of 3 finite 32-bit floats");
  file = triangle();
  file.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 1e300}}}}};
  file.node({{"camera", 0}});
  expectLoadError(file.writeEmbedded("znear.gltf"), "camera 0: znear");
  file = triangle();
  file.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 1e300}}}}};
  file.node({{"camera", 0}});
  expectLoadError(file.writeEmbedded("zfar.gltf"), "camera 0: zfar");
  file = triangle();
  file.json["extensionsUsed"] = {"KHR_lights_punctual"};
  file.json["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 1e300}}}}}}};
  file.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  expectLoadError(file.writeEmbedded("intensity.gltf"), "light 0: intensity");
}

TEST(GltfValues, HugePositionsStillGetUnitNormals) {
  // Finite float positions whose cross products overflow float.
  TestGltf file;
  const float big = 1e30f;
  const int position = file.positions({0, 0, 0, 0, 0, big, big, 0, 0});
  file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}})}});
  const Scene scene = loadGltf(file.writeEmbedded("huge.gltf"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  for (const Vertex& v : scene.meshes[0].vertices) {
    EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
  }
}

TEST(GltfValues, SparseAccessorsAreRefused) {
  TestGltf file = triangle();
  const int sparseIndices = file.accessor(std::vector<uint8_t>{1, 0, 0, 0}, "SCALAR", checks::kUnsignedByte, 1);
  const int sparseValues = file.accessor(std::vector<float>{0, 5, 0}, "VEC3", kFloat, 1);
  file.json["accessors"][0]["sparse"] = {
      {"count", 1},
      {"indices", {{"bufferView", file.json["accessors"][sparseIndices]["bufferView"]}, {"componentType", 5121}}},
      {"values", {{"bufferView", file.json["accessors"][sparseValues]["bufferView"]}}}};
  expectLoadError(file.writeEmbedded("sparse.gltf"), "POSITION accessor 0: sparse accessors are not supported");
}

}  // namespace
}  // namespace spec::scene

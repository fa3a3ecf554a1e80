// The JSON's own values are checked before tinygltf reads them: tinygltf
// truncates integers to int and drops optional properties of the wrong type.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "tests/scene/gltf_error_checks.h"

namespace spec::scene {
namespace {

using checks::expectLoadError;
using checks::TestGltf;
using checks::triangle;
using nlohmann::json;

TEST(GltfFields, IndicesBeyondIntAreOutOfRange) {
  // tinygltf read 4294967296 as bufferView 0 (the triangle rendered) and 4294967297 as bufferView 1.
  for (uint64_t bad : {uint64_t(1) << 32, (uint64_t(1) << 32) + 1}) {
    TestGltf file = triangle();
    file.json["accessors"][0]["bufferView"] = bad;
    expectLoadError(file.writeEmbedded("view_2_32.gltf"),
                    "accessor 0: bufferView " + std::to_string(bad) + " is out of range (the file has 2 bufferViews)");
  }
  TestGltf file = triangle();
  file.json["nodes"][0]["mesh"] = uint64_t(1) << 32;
  expectLoadError(file.writeEmbedded("mesh_2_32.gltf"), "node 0: mesh 4294967296 is out of range (the file has 1 meshes)");
  file = triangle();
  file.json["scene"] = uint64_t(1) << 32;
  expectLoadError(file.writeEmbedded("scene_2_32.gltf"), ".gltf: scene 4294967296 is out of range (the file has 1 scenes)");
  file = triangle();
  file.json["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
  file.json["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", uint64_t(1) << 32}}}};
  expectLoadError(file.writeEmbedded("light_2_32.gltf"),
                  "node 0: light 4294967296 is out of range (the file has 1 lights)");
}

TEST(GltfFields, OffsetsAndStridesMustBeExactNonNegativeIntegers) {
  TestGltf file = triangle();
  file.json["bufferViews"][0]["byteOffset"] = 1e20;
  expectLoadError(file.writeEmbedded("offset_1e20.gltf"), "bufferView 0: byteOffset 1e+20 is not an integer");
  file = triangle();
  file.json["bufferViews"][0]["byteStride"] = 1e20;
  expectLoadError(file.writeEmbedded("stride_1e20.gltf"), "bufferView 0: byteStride 1e+20 is not an integer");
  file = triangle();
  file.json["accessors"][0]["byteOffset"] = -1;
  expectLoadError(file.writeEmbedded("offset_minus1.gltf"), "accessor 0: byteOffset -1 is negative");
  file = triangle();
  file.json["accessors"][0]["byteOffset"] = uint64_t(1) << 40;
  expectLoadError(file.writeEmbedded("offset_2_40.gltf"),
                  "accessor 0: byteOffset 1099511627776 exceeds the loader's limit of 1073741824");
  file = triangle();
  file.json["accessors"][0]["bufferView"] = 1.0;  // tinygltf dropped a non-integer index: all zeros
  expectLoadError(file.writeEmbedded("view_float.gltf"), "accessor 0: bufferView 1.0 is not an integer");
  file = triangle();
  file.json["bufferViews"][0]["byteStride"] = 2;
  expectLoadError(file.writeEmbedded("stride_2.gltf"), "bufferView 0: byteStride 2 is below the minimum 4");
  file = triangle();
  file.json["meshes"][0]["primitives"][0]["mode"] = uint64_t(1) << 32 | 4;  // truncated, it read as TRIANGLES
  expectLoadError(file.writeEmbedded("mode_2_32.gltf"),
                  "mesh 0 primitive 0: mode 4294967300 is above the maximum 6");
  file = triangle();
  file.json["accessors"][0]["componentType"] = 5126.0;
  expectLoadError(file.writeEmbedded("component_float.gltf"), "accessor 0: componentType 5126.0 is not an integer");
}

TEST(GltfFields, TransformsMustBeNumberArraysOfTheirLength) {
  // tinygltf ignored a translation of the wrong type: the node sat at the origin.
  const std::pair<const char*, json> cases[] = {{"translation", "abc"},
                                                {"translation", {1, 2}},
                                                {"rotation", {0, 0, 0}},
                                                {"scale", {"a", "b", "c"}},
                                                {"matrix", {1, 0, 0, 1}}};
  for (const auto& [property, value] : cases) {
    TestGltf file = triangle();
    file.json["nodes"][0][property] = value;
    expectLoadError(file.writeEmbedded("transform.gltf"),
                    "node 0: " + std::string(property) + " " + value.dump() + " is not an array of");
  }
  TestGltf file = triangle();
  file.json["materials"] = {{{"pbrMetallicRoughness", {{"metallicFactor", "1"}}}}};
  file.json["meshes"][0]["primitives"][0]["material"] = 0;
  expectLoadError(file.writeEmbedded("metallic.gltf"),
                  "material 0 pbrMetallicRoughness: metallicFactor \"1\" is not a number");
}

TEST(GltfFields, NamedObjectsAreNamedAndLongNamesCut) {
  TestGltf file = triangle();
  const std::string longName(5000, 'n');
  file.json["nodes"][0]["name"] = longName;
  file.json["nodes"][0]["translation"] = "abc";
  // expectLoadError also bounds the message's length.
  expectLoadError(file.writeEmbedded("long_name.gltf"), "node 0 \"" + longName.substr(0, 200) + "...\": translation");
}

TEST(GltfFields, MalformedJsonQuotesAreCut) {
  // nlohmann quotes the token it stopped in: here a data URI of 11,000 characters without its closing quote.
  TestGltf file = triangle();
  file.bin.resize(8250);
  file.writeEmbedded("unterminated.gltf");  // fills in the buffer
  std::string text = file.json.dump();
  const size_t uriEnd = text.find("\"", text.find("data:"));
  text.erase(uriEnd, 1);
  expectLoadError(TestGltf::writeText("unterminated.gltf", text), "malformed JSON: parse error at line 1");
}

TEST(GltfFields, ValidFilesStillLoad) {
  // The checks accept what the glTF schema allows: integers written as integers, arrays of the right length.
  TestGltf file = triangle();
  file.json["nodes"][0]["translation"] = {1, 2.5, -3};
  file.json["nodes"][0]["rotation"] = {0, 0, 0, 1};
  file.json["nodes"][0]["scale"] = {2, 2, 2};
  file.json["bufferViews"][0]["byteStride"] = 12;
  file.json["accessors"][0]["byteOffset"] = 0;
  const Scene scene = loadGltf(file.writeEmbedded("valid.gltf"));
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_EQ(glm::vec3(scene.instances[0].transform[3]), glm::vec3(1.0f, 2.5f, -3.0f));
}

}  // namespace
}  // namespace spec::scene

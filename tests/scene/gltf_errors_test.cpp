// Each kind of bad glTF input gives one spec::Error line naming the file and the problem.
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "tests/scene/gltf_error_checks.h"

namespace spec::scene {
namespace {

using checks::expectLoadError;
using checks::kFloat;
using checks::kUnsignedShort;
using checks::TestGltf;
using checks::triangle;
using nlohmann::json;

TEST(GltfErrors, MissingFile) {
  const std::string path = (checks::testFolder() / "absent.gltf").string();
  expectLoadError(path, "file not found");
}

TEST(GltfErrors, MalformedJson) {
  expectLoadError(TestGltf::writeText("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {]"),
                  "malformed JSON");
}

TEST(GltfErrors, TruncatedGlb) {
  const std::string path = triangle().writeGlb("whole.glb");
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 10);
  expectLoadError(path, "truncated GLB: the header declares " + std::to_string(size) + " bytes");
}

TEST(GltfErrors, GlbCutInsideItsHeader) {
  const std::string path = triangle().writeGlb("stub.glb");
  std::filesystem::resize_file(path, 14);
  expectLoadError(path, "truncated GLB");
}

TEST(GltfErrors, GlbHeaderDeclaringTooFewBytes) {
  // A declared length below the 20 bytes of header made the JSON chunk's bound wrap around:
  // the loader read past the end of the file's bytes.
  const std::string path = triangle().writeGlb("short_header.glb");
  std::vector<char> bytes(std::filesystem::file_size(path));
  std::ifstream(path, std::ios::binary).read(bytes.data(), std::streamsize(bytes.size()));
  bytes[8] = 12, bytes[9] = bytes[10] = bytes[11] = 0;
  bytes[12] = char(0xF0), bytes[13] = bytes[14] = bytes[15] = char(0xFF);  // JSON chunk of ~4 GB
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  expectLoadError(path, "invalid GLB: the header declares 12 bytes, too few for the header and a chunk");
}

TEST(GltfErrors, MissingExternalBuffer) {
  const std::string path = triangle().writeExternal("lost.gltf");
  std::filesystem::remove(checks::testFolder() / "lost.bin");
  expectLoadError(path, "buffer 0: external file \"lost.bin\" not found");
}

TEST(GltfErrors, ShortExternalBuffer) {
  const std::string path = triangle().writeExternal("short.gltf");
  std::filesystem::resize_file(checks::testFolder() / "short.bin", 20);
  expectLoadError(path, "has 20 bytes, fewer than its byteLength");
}

TEST(GltfErrors, ShortEmbeddedBuffer) {
  TestGltf file = triangle();
  const std::string path = file.writeEmbedded("short_uri.gltf");
  file.json["buffers"][0]["byteLength"] = file.bin.size() + 16;
  TestGltf::writeText("short_uri.gltf", file.json.dump());
  expectLoadError(path, "buffer 0: data URI holds " + std::to_string(file.bin.size()) +
                            " bytes, fewer than its byteLength " + std::to_string(file.bin.size() + 16));
}

TEST(GltfErrors, EmbeddedBufferThatIsNotBase64) {
  TestGltf file = triangle();
  file.writeEmbedded("not_base64.gltf");  // fills in the buffer
  std::string uri = file.json["buffers"][0]["uri"];
  const size_t comma = uri.find(',');
  uri[comma + 5] = '*';
  file.json["buffers"][0]["uri"] = uri;
  expectLoadError(TestGltf::writeText("not_base64.gltf", file.json.dump()),
                  "buffer 0: data URI holds a character that is not base64 at position " + std::to_string(comma + 5));
}

TEST(GltfErrors, BufferViewOutsideBuffer) {
  TestGltf file = triangle();
  file.json["bufferViews"][0]["byteLength"] = 400;
  expectLoadError(file.writeEmbedded("view.gltf"), "bufferView 0 (bytes 0 to 400) lies outside buffer 0");
}

TEST(GltfErrors, AccessorOverrunsBufferView) {
  TestGltf file = triangle();
  file.json["accessors"][0]["count"] = 4;
  expectLoadError(file.writeEmbedded("count.gltf"), "POSITION accessor 0: 4 elements of 12 bytes");
}

TEST(GltfErrors, AccessorOffsetAndStrideOverrunBufferView) {
  TestGltf file = triangle();
  file.json["accessors"][0]["byteOffset"] = 4;
  expectLoadError(file.writeEmbedded("offset.gltf"), "overrun bufferView 0 (36 bytes)");
  file.json["accessors"][0]["byteOffset"] = 0;
  file.json["bufferViews"][0]["byteStride"] = 16;
  expectLoadError(file.writeEmbedded("stride.gltf"), "(stride 16) from byteOffset 0 overrun bufferView 0");
}

TEST(GltfErrors, StrideSmallerThanElement) {
  TestGltf file = triangle();
  file.json["bufferViews"][0]["byteStride"] = 8;
  expectLoadError(file.writeEmbedded("small_stride.gltf"), "byteStride 8 is smaller than the element size 12");
}

TEST(GltfErrors, AccessorIndexOutOfRange) {
  TestGltf file = triangle();
  file.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
  expectLoadError(file.writeEmbedded("accessor.gltf"),
                  "POSITION accessor 9 is out of range (the file has 2 accessors)");
}

TEST(GltfErrors, BufferViewIndexOutOfRange) {
  TestGltf file = triangle();
  file.json["accessors"][1]["bufferView"] = 7;
  expectLoadError(file.writeEmbedded("view_index.gltf"),
                  "accessor 1: bufferView 7 is out of range (the file has 2 bufferViews)");
}

TEST(GltfErrors, IndexValueOutOfRange) {
  TestGltf file;
  const int position = file.positions(checks::upTriangle());
  const int indices = file.accessor(std::vector<uint16_t>{0, 1, 5}, "SCALAR", kUnsignedShort, 3);
  file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}, {"indices", indices}})}});
  expectLoadError(file.writeEmbedded("index.gltf"), "index 5 at position 2 is out of range (3 vertices)");
}

TEST(GltfErrors, WrongAccessorTypes) {
  TestGltf file = triangle();
  file.json["accessors"][0]["type"] = "VEC2";
  expectLoadError(file.writeEmbedded("vec2.gltf"), "POSITION accessor 0: has VEC2 of FLOAT, expected VEC3 of FLOAT");
  file = triangle();
  file.json["accessors"][0]["componentType"] = kUnsignedShort;
  expectLoadError(file.writeEmbedded("short_pos.gltf"), "has VEC3 of UNSIGNED_SHORT, expected VEC3 of FLOAT");
  file = triangle();
  file.json["accessors"][1]["componentType"] = kFloat;
  expectLoadError(file.writeEmbedded("float_idx.gltf"), "indices accessor 1: has SCALAR of FLOAT");
  file = triangle();
  const int uv = file.accessor(std::vector<uint8_t>{0, 0, 0, 255, 255, 0}, "VEC2", checks::kUnsignedByte, 3);
  file.json["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
  expectLoadError(file.writeEmbedded("uv.gltf"),
                  "TEXCOORD_0 accessor 2: has UNSIGNED_BYTE components that are not normalized");
}

TEST(GltfErrors, NonFinitePositions) {
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    TestGltf file;
    std::vector<float> xyz = checks::upTriangle();
    xyz[4] = bad;
    file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", file.positions(xyz)}}}})}});
    expectLoadError(file.writeEmbedded("nan.gltf"), "POSITION of vertex 1 is not finite");
  }
}

TEST(GltfErrors, UnsupportedPrimitiveModes) {
  const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
  for (int mode = 0; mode < 4; ++mode) {
    TestGltf file = triangle();
    file.json["meshes"][0]["primitives"][0]["mode"] = mode;
    expectLoadError(file.writeEmbedded("mode.gltf"),
                    std::string("mesh 0 primitive 0: unsupported primitive mode ") + names[mode]);
  }
}

TEST(GltfErrors, BadReflectorShape) {
  TestGltf file = triangle();
  file.json["nodes"][0]["extras"] = {{"reflector", {{"shape", "cube"}}}};
  expectLoadError(file.writeEmbedded("shape.gltf"),
                  "node 0: reflector shape \"cube\" is not \"sphere\", \"ellipsoid\" or \"mesh\"");
  file.json["nodes"][0]["extras"] = {{"reflector", {{"center", {1, 2}}}}};
  expectLoadError(file.writeEmbedded("center.gltf"),
                  "node 0: reflector center [1,2] is not an array of 3 finite 32-bit floats");
}

TEST(GltfErrors, CameraIndexOutOfRange) {
  TestGltf file = triangle();
  file.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
  file.node({{"name", "eye"}, {"camera", 3}});
  expectLoadError(file.writeEmbedded("camera.gltf"),
                  "node 1 \"eye\": camera 3 is out of range (the file has 1 cameras)");
}

TEST(GltfErrors, OtherIndicesOutOfRange) {
  TestGltf file = triangle();
  file.json["nodes"][0]["mesh"] = 4;
  expectLoadError(file.writeEmbedded("mesh.gltf"), "node 0: mesh 4 is out of range");
  file = triangle();
  file.json["meshes"][0]["primitives"][0]["material"] = 2;
  expectLoadError(file.writeEmbedded("material.gltf"), "material 2 is out of range");
  file = triangle();
  file.json["nodes"][0]["children"] = {0};
  expectLoadError(file.writeEmbedded("cycle.gltf"), "node 0: reached twice");
  file = triangle();
  file.json["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  expectLoadError(file.writeEmbedded("light.gltf"), "node 0: light 0 is out of range (the file has 0 lights)");
}

TEST(GltfErrors, UnsupportedRequiredExtension) {
  TestGltf file = triangle();
  file.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  file.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  expectLoadError(file.writeEmbedded("draco.gltf"),
                  "requires extension KHR_draco_mesh_compression, which is not supported");
}

TEST(GltfErrors, NonsenseValues) {
  TestGltf file = triangle();
  file.json["materials"] = {{{"pbrMetallicRoughness", {{"roughnessFactor", 2.5}}}}};
  file.json["meshes"][0]["primitives"][0]["material"] = 0;
  expectLoadError(file.writeEmbedded("roughness.gltf"), "material 0: roughnessFactor 2.500000 is outside [0, 1]");
  file = triangle();
  file.json["nodes"][0]["rotation"] = {0, 0, 0, 0};
  expectLoadError(file.writeEmbedded("rotation.gltf"), "node 0: rotation is a zero quaternion");
  file = triangle();
  file.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", -1.0}, {"znear", 0.1}}}}};
  file.node({{"camera", 0}});
  expectLoadError(file.writeEmbedded("yfov.gltf"), "camera 0: yfov -1.000000 is not in (0, pi) radians");
}

}  // namespace
}  // namespace spec::scene

// Files built to crash the loader, exhaust its memory or block it: each loads,
// or fails with one spec::Error line, without a crash, a hang or a huge allocation.
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/scene/gltf_error_checks.h"

namespace spec::scene {
namespace {

using checks::expectLoadError;
using checks::TestGltf;
using checks::triangle;
using nlohmann::json;

// A chain of nodes `depth` deep, each translated by 0.001 along x, with the triangle at its end.
TestGltf nodeChain(int depth) {
  TestGltf file = triangle();
  const int mesh = file.json["nodes"][0]["mesh"];
  file.json["nodes"] = json::array();
  file.json["scenes"][0]["nodes"] = {0};
  for (int i = 0; i < depth; ++i) {
    json node = {{"translation", {0.001, 0.0, 0.0}}};
    if (i + 1 < depth) node["children"] = {i + 1};
    else node["mesh"] = mesh;
    file.json["nodes"].push_back(node);
  }
  return file;
}

TEST(GltfHostile, DeepNodeHierarchyLoads) {
  // 20,000 levels overflowed the stack of a recursive walk.
  const Scene scene = loadGltf(nodeChain(20000).writeEmbedded("deep_nodes.gltf"));
  ASSERT_EQ(scene.instances.size(), 1u);
  EXPECT_NEAR(scene.instances[0].transform[3][0], 20.0f, 0.05f);
}

TEST(GltfHostile, NodeOrderIsDepthFirst) {
  // The walk without recursion keeps the order a recursive one had: a node, then its children in order.
  TestGltf file = triangle();
  const int mesh = file.json["nodes"][0]["mesh"];
  file.json["nodes"] = {{{"name", "a"}, {"children", {1, 3}}, {"mesh", mesh}},
                        {{"name", "b"}, {"children", {2}}, {"mesh", mesh}},
                        {{"name", "c"}, {"mesh", mesh}},
                        {{"name", "d"}, {"mesh", mesh}},
                        {{"name", "e"}, {"mesh", mesh}}};
  file.json["scenes"][0]["nodes"] = {0, 4};
  const Scene scene = loadGltf(file.writeEmbedded("order.gltf"));
  std::string order;
  for (const Instance& instance : scene.instances) order += instance.name;
  EXPECT_EQ(order, "abcde");
}

// A file whose node extras hold arrays nested `depth` deep.
std::string deepExtras(const std::string& name, int depth) {
  TestGltf file = triangle();
  file.json["nodes"][0]["extras"] = "DEEP";
  file.writeEmbedded(name);  // fills in the buffer
  std::string text = file.json.dump();
  text.replace(text.find("\"DEEP\""), 6, std::string(size_t(depth), '[') + std::string(size_t(depth), ']'));
  return TestGltf::writeText(name, text);
}

TEST(GltfHostile, DeeplyNestedJsonIsRefused) {
  // 100,000 levels crashed tinygltf, whose conversion of extras recurses.
  expectLoadError(deepExtras("deep_json.gltf", 100000),
                  "malformed glTF: JSON arrays and objects nested deeper than the loader's limit of 256 levels");
  // Nesting within the limit loads (the node object and the file around it take 3 levels).
  EXPECT_EQ(loadGltf(deepExtras("nested_json.gltf", 250)).instances.size(), 1u);
}

TEST(GltfHostile, TooManyJsonValuesAreRefused) {
  // 34 MB of "[0,0,...]" in extras: 2^24 + 1 values, which tinygltf would copy twice more.
  TestGltf file = triangle();
  file.json["nodes"][0]["extras"] = "MANY";
  file.writeEmbedded("many.gltf");  // fills in the buffer
  std::string zeros(2 * ((size_t(1) << 24) + 1) + 1, '0');
  zeros.front() = '[';
  for (size_t i = 2; i + 1 < zeros.size(); i += 2) zeros[i] = ',';
  zeros.back() = ']';
  std::string text = file.json.dump();
  text.replace(text.find("\"MANY\""), 6, zeros);
  expectLoadError(TestGltf::writeText("many.gltf", text),
                  "malformed glTF: more JSON values and keys than the loader's limit of 16777216");
}

TEST(GltfHostile, AccessorWithoutBufferViewCannotOutgrowTheFile) {
  // A 22 KB GLB whose POSITION has no bufferView and 2^28 elements grew past 11 GB.
  TestGltf file = triangle();
  file.json["accessors"][0].erase("bufferView");
  file.json["accessors"][0]["count"] = uint64_t(1) << 28;
  expectLoadError(file.writeGlb("zeros.glb"),
                  "POSITION accessor 0: 268435456 elements of 12 bytes (3221225472 bytes) without a bufferView "
                  "would expand past the file's own");
  // 2^31 threw std::bad_alloc; it is refused while the JSON is checked.
  file.json["accessors"][0]["count"] = uint64_t(1) << 31;
  expectLoadError(file.writeGlb("zeros31.glb"), "accessor 0: count 2147483648 exceeds the loader's limit of 1073741824");
  // A few zeros, within the file's size, read as zeros.
  file.json["accessors"][0]["count"] = 3;
  file.json["meshes"][0]["primitives"][0].erase("indices");
  const Scene scene = loadGltf(file.writeGlb("three_zeros.glb"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].vertices.size(), 3u);
  EXPECT_EQ(scene.meshes[0].vertices[2].position, glm::vec3(0.0f));
}

TEST(GltfHostile, SharedAccessorsCannotMultiplyTheFile) {
  // 300 KB of positions named by 300 meshes would decode to 92 MB: more than the
  // 64 MiB plus 16 bytes per byte of file that a scene may read.
  TestGltf file;
  std::vector<float> xyz(3 * 25602);  // 8534 triangles
  for (size_t i = 0; i < xyz.size(); ++i) xyz[i] = float(i % 7);
  const int position = file.positions(xyz);
  for (int m = 0; m < 300; ++m) file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}})}});
  const std::string path = file.writeGlb("shared.glb");
  const uint64_t budget = (uint64_t(64) << 20) + 16 * std::filesystem::file_size(path);
  expectLoadError(path, "POSITION accessor 0: 25602 elements of 12 bytes (307224 bytes) would take the scene past "
                        "the loader's limit of " + std::to_string(budget) + " bytes of accessor data");
}

TEST(GltfHostile, DeviceIsRefused) {
  // --scene /dev/zero read until memory ran out.
  expectLoadError("/dev/zero", "is a character device, not a regular file");
}

TEST(GltfHostile, FifoIsRefusedWithoutBlocking) {
  // A FIFO with no writer blocked forever when opened for reading.
  const std::string fifo = (checks::testFolder() / "scene.gltf").string();
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectLoadError(fifo, "is a FIFO, not a regular file");
}

TEST(GltfHostile, DirectoryIsRefused) {
  expectLoadError(checks::testFolder().string(), "is a directory, not a glTF file");
}

TEST(GltfHostile, OversizedFileIsRefusedBeforeReading) {
  const std::string path = (checks::testFolder() / "huge.gltf").string();
  { std::ofstream(path) << "{}"; }
  std::filesystem::resize_file(path, (uint64_t(1) << 30) + 1);  // sparse: takes no disk space
  expectLoadError(path, "is 1073741825 bytes, over the loader's limit of 1073741824 bytes");
  std::filesystem::remove(path);
}

TEST(GltfHostile, ExternalFifosAreRefusedWithoutBlocking) {
  const std::filesystem::path folder = checks::testFolder();
  std::filesystem::remove(folder / "pipe.bin");
  ASSERT_EQ(::mkfifo((folder / "pipe.bin").c_str(), 0600), 0);
  TestGltf file = triangle();
  file.writeExternal("pipe_buffer.gltf");
  file.json["buffers"][0]["uri"] = "pipe.bin";
  expectLoadError(TestGltf::writeText("pipe_buffer.gltf", file.json.dump()),
                  "buffer 0: external file \"pipe.bin\" is a FIFO, not a regular file");

  // Images are opened by tinygltf itself, whose existence check opened (and so blocked on) the FIFO.
  file = triangle();
  file.json["images"] = {{{"uri", "pipe.bin"}}};
  expectLoadError(file.writeEmbedded("pipe_image.gltf"), "pipe.bin\": is a FIFO, not a regular file");
}

// A PNG header declaring `width` x `height` pixels, with no pixel data.
std::vector<uint8_t> pngHeader(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) png.push_back(uint8_t(v >> shift));
  png.insert(png.end(), {8, 6, 0, 0, 0, 0, 0, 0, 0});  // 8-bit RGBA, then a CRC stb does not check
  return png;
}

TEST(GltfHostile, ImageDimensionsAreCheckedBeforeDecoding) {
  TestGltf file = triangle();
  file.json["images"] = {{{"uri", "data:image/png;base64," + checks::base64(pngHeader(16384, 16384))}}};
  expectLoadError(file.writeEmbedded("big_image.gltf"),
                  "image 0: 16384 x 16384 pixels exceed the loader's limit of 67108864 pixels");
}

TEST(GltfHostile, EmptyImageDataUriIsRefused) {
  // tinygltf took the address of the first decoded byte, throwing std::out_of_range.
  TestGltf file = triangle();
  file.json["images"] = {{{"uri", "data:image/png;base64,"}}};
  expectLoadError(file.writeEmbedded("empty_image.gltf"), "image 0: data URI holds no bytes");
  file.json["images"] = {{{"uri", "data:image/png;base64,="}}};  // padding alone
  expectLoadError(file.writeEmbedded("padding_image.gltf"), "image 0: data URI holds no bytes");
}

TEST(GltfHostile, ZeroLengthGlbBufferIsRefused) {
  // tinygltf threw std::out_of_range, which reached the user as "unexpected error".
  TestGltf file = triangle();
  file.json["buffers"] = {{{"byteLength", 0}}};
  expectLoadError(TestGltf::writeGlbAsIs("empty_buffer.glb", file.json, file.bin),
                  "buffer 0: byteLength 0 is below the minimum 1");
}

TEST(GltfHostile, WorldTransformOverflowIsRefused) {
  // Each scale is a finite float; their product is not.
  TestGltf file = triangle();
  file.json["nodes"][0]["scale"] = {1e30, 1e30, 1e30};
  file.json["nodes"].push_back({{"scale", {1e30, 1e30, 1e30}}, {"children", {0}}});
  file.json["scenes"][0]["nodes"] = {1};
  expectLoadError(file.writeEmbedded("overflow.gltf"), "node 0: world transform is not finite");
}

}  // namespace
}  // namespace spec::scene

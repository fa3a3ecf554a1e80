#pragma once
// Builds small glTF files for the loader tests: a JSON document and one binary
// buffer, written as .gltf with a data-URI buffer, .gltf with an external .bin,
// or .glb. Tests edit `json` directly to make bad files.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace spec::scene::checks {

// A folder for this test's files: $SPECULAR_TEST_OUTPUT, or the system temp folder.
inline std::filesystem::path testFolder() {
  const char* out = std::getenv("SPECULAR_TEST_OUTPUT");
  std::filesystem::path folder = out && *out ? std::filesystem::path(out)
                                             : std::filesystem::temp_directory_path() / "specular_scene_tests";
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  folder /= std::string(info->test_suite_name()) + "." + info->name();
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125;

struct TestGltf {
  nlohmann::json json = {{"asset", {{"version", "2.0"}}},
                         {"buffers", nlohmann::json::array()},
                         {"bufferViews", nlohmann::json::array()},
                         {"accessors", nlohmann::json::array()},
                         {"meshes", nlohmann::json::array()},
                         {"nodes", nlohmann::json::array()},
                         {"scenes", {{{"nodes", nlohmann::json::array()}}}},
                         {"scene", 0}};
  std::vector<uint8_t> bin;

  // A buffer view holding `data` and an accessor over all of it; returns the accessor.
  template <typename T>
  int accessor(const std::vector<T>& data, const char* type, int componentType, size_t count,
               bool normalized = false) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + data.size() * sizeof(T));
    std::memcpy(bin.data() + offset, data.data(), data.size() * sizeof(T));
    json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}});
    nlohmann::json a = {{"bufferView", json["bufferViews"].size() - 1},
                        {"componentType", componentType},
                        {"count", count},
                        {"type", type}};
    if (normalized) a["normalized"] = true;
    json["accessors"].push_back(a);
    return int(json["accessors"].size() - 1);
  }

  int positions(const std::vector<float>& xyz) { return accessor(xyz, "VEC3", kFloat, xyz.size() / 3); }

  // A mesh with one primitive; returns the mesh index.
  int mesh(nlohmann::json primitive) {
    json["meshes"].push_back({{"primitives", {primitive}}});
    return int(json["meshes"].size() - 1);
  }

  // A node, listed as a root of scene 0 when `root`; returns its index.
  int node(nlohmann::json node, bool root = true) {
    json["nodes"].push_back(node);
    const int index = int(json["nodes"].size() - 1);
    if (root) json["scenes"][0]["nodes"].push_back(index);
    return index;
  }

  std::string writeEmbedded(const std::string& name) {
    if (bin.empty()) return writeText(name, json.dump(1));
    json["buffers"] = {{{"byteLength", bin.size()},
                        {"uri", "data:application/octet-stream;base64," + base64(bin)}}};
    return writeText(name, json.dump(1));
  }

  std::string writeExternal(const std::string& name) {
    const std::filesystem::path folder = testFolder();
    const std::string binName = std::filesystem::path(name).stem().string() + ".bin";
    std::ofstream(folder / binName, std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), bin.size());
    json["buffers"] = {{{"byteLength", bin.size()}, {"uri", binName}}};
    return writeText(name, json.dump(1));
  }

  std::string writeGlb(const std::string& name) {
    json["buffers"] = {{{"byteLength", bin.size()}}};
    return writeGlbAsIs(name, json, bin);
  }

  // A GLB of `json` and `bin` exactly as given (buffers included), for files that break the rules.
  static std::string writeGlbAsIs(const std::string& name, const nlohmann::json& json, const std::vector<uint8_t>& bin) {
    std::string text = json.dump();
    while (text.size() % 4) text += ' ';
    std::vector<uint8_t> body = bin;
    while (body.size() % 4) body.push_back(0);
    std::vector<uint8_t> out;
    auto u32 = [&out](uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    u32(0x46546C67);
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + body.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(body.size()));
    u32(0x004E4942);
    out.insert(out.end(), body.begin(), body.end());
    const std::filesystem::path path = testFolder() / name;
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(out.data()), out.size());
    return path.string();
  }

  static std::string writeText(const std::string& name, const std::string& text) {
    const std::filesystem::path path = testFolder() / name;
    std::ofstream(path) << text;
    return path.string();
  }
};

// A unit right triangle in the XZ plane, counter-clockwise seen from +Y.
inline std::vector<float> upTriangle() { return {0, 0, 0, 0, 0, 1, 1, 0, 0}; }

}  // namespace spec::scene::checks

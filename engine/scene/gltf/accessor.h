#pragma once
// Reads glTF accessors with every index, offset, stride and count checked
// against the buffer view and the buffer first (tinygltf checks few of these),
// so a bad file gives a spec::Error instead of an out-of-bounds read.
// Internal to the glTF loader.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

namespace spec::scene::gltf {

class AccessorReader {
 public:
  // `path` names the file in error messages.
  AccessorReader(const tinygltf::Model& model, const std::string& path) : model_(model), path_(path) {}

  // A VEC3 FLOAT accessor (POSITION, NORMAL); `semantic` names it in errors.
  std::vector<glm::vec3> readVec3(int accessor, const std::string& semantic) const;
  // TEXCOORD_n: VEC2 of FLOAT, or of normalized UNSIGNED_BYTE / UNSIGNED_SHORT.
  std::vector<glm::vec2> readTexcoord(int accessor, const std::string& semantic) const;
  // Indices: SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT.
  std::vector<uint32_t> readIndices(int accessor) const;

 private:
  // Where an accessor's elements lie: element i starts at data + i * stride.
  // data is null for an accessor without a buffer view (all zeros).
  struct Elements {
    const uint8_t* data = nullptr;
    size_t stride = 0;
    size_t count = 0;
    int componentType = 0;
  };
  const tinygltf::Accessor& accessorAt(int accessor, const std::string& semantic) const;
  Elements locate(int index, const tinygltf::Accessor& accessor, const std::string& semantic,
                  size_t elementSize) const;
  [[noreturn]] void fail(int accessor, const std::string& semantic, const std::string& problem) const;

  const tinygltf::Model& model_;
  std::string path_;
};

}  // namespace spec::scene::gltf

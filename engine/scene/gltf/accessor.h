#pragma once
// Reads glTF accessors with every index, offset, stride and count checked
// against the buffer view and the buffer first (tinygltf checks few of these),
// so a bad file gives a spec::Error instead of an out-of-bounds read, and with
// every read's size checked before allocation against a budget
// (decodedBudget for the whole scene; for accessors without a buffer view,
// which read as zeros, no more bytes than the file has). Internal to the glTF
// loader.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "engine/scene/gltf/limits.h"

namespace spec::scene::gltf {

class AccessorReader {
 public:
  // `path` names the file in error messages; `fileBytes` is its size;
  // `budget` the bytes all reads together may return (decodedBudget(fileBytes)).
  AccessorReader(const tinygltf::Model& model, const std::string& path, uint64_t fileBytes,
                 uint64_t budget)
      : model_(model), path_(path), fileBytes_(fileBytes), decodedBudget_(budget) {}

  // A VEC3 FLOAT accessor (POSITION, NORMAL); `semantic` names it in errors.
  std::vector<glm::vec3> readVec3(int accessor, const std::string& semantic);
  // TEXCOORD_n: VEC2 of FLOAT, or of normalized UNSIGNED_BYTE / UNSIGNED_SHORT.
  std::vector<glm::vec2> readTexcoord(int accessor, const std::string& semantic);
  // Indices: SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT.
  std::vector<uint32_t> readIndices(int accessor);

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
  // Also charges the read's decoded size (`decodedSize` bytes per element) to the budget.
  Elements locate(int index, const tinygltf::Accessor& accessor, const std::string& semantic, size_t elementSize,
                  size_t decodedSize);
  [[noreturn]] void fail(int accessor, const std::string& semantic, const std::string& problem) const;

  const tinygltf::Model& model_;
  std::string path_;
  uint64_t fileBytes_;
  uint64_t decodedBudget_;
  uint64_t decodedBytes_ = 0;  // charged so far, for the whole scene
};

}  // namespace spec::scene::gltf

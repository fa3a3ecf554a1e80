#pragma once
// Reads a .gltf or .glb file into a tinygltf::Model, checking first what
// tinygltf reports poorly, not at all, or crashes on: a missing, special or
// oversized file, malformed or too deeply nested JSON, integers and numbers
// of the wrong kind or range, a truncated GLB container, and buffers (external
// .bin, data URI or GLB chunk) shorter than their byteLength. Internal to the
// glTF loader.
#include <cstdint>
#include <string>

#include <tiny_gltf.h>

namespace spec::scene::gltf {

struct LoadedModel {
  tinygltf::Model model;
  uint64_t fileBytes = 0;  // the size of the scene file itself
};

// Throws spec::Error("<path>: <problem>").
LoadedModel readModel(const std::string& path);

}  // namespace spec::scene::gltf

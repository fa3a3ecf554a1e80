#pragma once
// Reads a .gltf or .glb file into a tinygltf::Model, checking first what
// tinygltf reports poorly or not at all: a missing file, malformed JSON, a
// truncated GLB container, and buffers (external .bin, data URI or GLB chunk)
// shorter than their byteLength. Internal to the glTF loader.
#include <string>

#include <tiny_gltf.h>

namespace spec::scene::gltf {

// Throws spec::Error("<path>: <problem>").
tinygltf::Model readModel(const std::string& path);

}  // namespace spec::scene::gltf

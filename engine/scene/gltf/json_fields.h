#pragma once
// Checks the glTF JSON's own values before tinygltf reads them. tinygltf casts
// integers to `int` (bufferView 4294967297 becomes 1), casts doubles to size_t
// (byteOffset 1e20), and silently drops an optional property of the wrong type
// ("translation": "abc" becomes no translation). So every index, offset,
// stride, count and enum the loader relies on must be an exact non-negative
// integer in range, and every number or number array a number of the right
// length. Internal to the glTF loader.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace spec::scene::gltf {

// Throws spec::Error("<path>: <object>: <field> <value> <problem>").
void checkJsonFields(const nlohmann::json& gltf, const std::string& path);

}  // namespace spec::scene::gltf

#pragma once
// Writes a Scene as glTF 2.0, so tests and tools can build glTF inputs from
// scenes made in code. The result loads back through loadGltf into the same
// scene (instances become nodes with matrix transforms; reflectors are written
// as node extras, cameras as nodes looking down -Z, lights as
// KHR_lights_punctual). One caveat: the loader treats every perfect-mirror
// material (metallic 1, roughness 0) as a reflector, so a non-reflector
// instance with such a material comes back as a reflector.
#include <string>

#include "engine/scene/scene.h"

namespace spec::scene {

enum class GltfContainer {
  EmbeddedBuffer,  // .gltf with a base64 data-URI buffer
  ExternalBuffer,  // .gltf beside <stem>.bin
  Binary,          // .glb
};

// Throws spec::Error("<path>: ...") when the file cannot be written.
void writeGltf(const Scene& scene, const std::string& path, GltfContainer container);

}  // namespace spec::scene

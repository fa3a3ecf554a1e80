// libFuzzer target: spec::scene::loadGltf on arbitrary bytes, written to a file
// whose extension (SPECULAR_FUZZ_EXTENSION: ".gltf" or ".glb") picks the parser.
// The loader promises a spec::Error naming the file for every bad input, and a
// scene whose every index is in range, since the renderers index with them
// unchecked; anything else (a crash, a leak, another exception, an index out of
// range) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/base/error.h"
#include "engine/scene/gltf_loader.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "loadGltf returned a scene that breaks its contract: %s\n", what);
    std::abort();
  }
}

void checkScene(const spec::scene::Scene& scene) {
  for (const spec::scene::Mesh& mesh : scene.meshes) {
    require(mesh.indices.size() % 3 == 0, "a mesh's index count is not a multiple of 3");
    for (uint32_t index : mesh.indices) require(index < mesh.vertices.size(), "a vertex index is out of range");
  }
  for (const spec::scene::Texture& texture : scene.textures)
    require(texture.rgba8.size() == size_t(texture.width) * texture.height * 4, "a texture's size does not match");
  for (const spec::scene::Material& material : scene.materials)
    require(material.baseColorTexture >= -1 && material.baseColorTexture < int64_t(scene.textures.size()),
            "a material's texture index is out of range");
  for (const spec::scene::Instance& instance : scene.instances) {
    require(instance.mesh < scene.meshes.size(), "an instance's mesh index is out of range");
    require(instance.material < scene.materials.size(), "an instance's material index is out of range");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = spec::fuzz::writeInputFile(data, size, SPECULAR_FUZZ_EXTENSION);
  try {
    checkScene(spec::scene::loadGltf(path));
  } catch (const spec::Error&) {
    // The promised outcome for a bad file.
  }
  return 0;
}

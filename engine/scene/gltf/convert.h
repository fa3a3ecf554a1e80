#pragma once
// Conversions of single glTF objects (node transforms, materials, textures,
// cameras, lights, reflector extras) into scene types, each validating its
// values. Internal to the glTF loader; errors read "<path>: <where>: <problem>".
#include <map>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "engine/scene/scene.h"

namespace spec::scene::gltf {

// `node 3 "Lamp"` (the name only when there is one), for error messages.
std::string describe(const char* kind, size_t index, const std::string& name);

// The node's local transform from its matrix or its TRS properties.
glm::mat4 localTransform(const tinygltf::Node& node, const std::string& path, const std::string& where);

// Decodes each glTF image once into Scene::textures.
class TextureTable {
 public:
  // The Scene texture index of glTF texture `texture` (range-checked).
  int32_t textureIndex(const tinygltf::Model& model, int texture, Scene& scene, const std::string& path);

 private:
  std::map<int, int32_t> sceneIndexOfImage_;
};

Material convertMaterial(const tinygltf::Model& model, size_t index, Scene& scene, TextureTable& textures,
                         const std::string& path);

// glTF's metallic-roughness defaults, for primitives without a material.
Material defaultMaterial();

// metallicFactor 1 and roughnessFactor 0.
bool isPerfectMirror(const Material& material);

// The camera `camera` (range-checked) seen through a node's world transform;
// nothing for orthographic cameras, which the renderers do not support.
std::optional<Camera> convertCamera(const tinygltf::Model& model, int camera, const glm::mat4& world,
                                    const std::string& path, const std::string& where);

// KHR_lights_punctual light `light` (range-checked) placed by a node's world
// transform: position is the node's origin, direction its -Z axis.
Light convertLight(const tinygltf::Model& model, int light, const glm::mat4& world, const std::string& path,
                   const std::string& where);

// The light index in a node's KHR_lights_punctual extension, -1 when none.
int nodeLight(const tinygltf::Node& node, const std::string& path, const std::string& where);

// The reflector described by a node's extras (their JSON text), if any.
std::optional<Reflector> reflectorFromExtras(const std::string& extrasJson, const std::string& path,
                                             const std::string& where);

}  // namespace spec::scene::gltf

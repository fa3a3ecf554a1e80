#include "engine/scene/scene_builder.h"

#include <glm/gtc/matrix_transform.hpp>

namespace spec::scene {

uint32_t addMesh(Scene& scene, Mesh mesh, const std::string& name) {
  mesh.name = name;
  scene.meshes.push_back(std::move(mesh));
  return uint32_t(scene.meshes.size() - 1);
}

uint32_t addMaterial(Scene& scene, const std::string& name, glm::vec3 color, float metallic, float roughness) {
  Material material;
  material.name = name;
  material.baseColorFactor = glm::vec4(color, 1.0f);
  material.metallic = metallic;
  material.roughness = roughness;
  scene.materials.push_back(material);
  return uint32_t(scene.materials.size() - 1);
}

uint32_t addMaterial(Scene& scene, glm::vec3 color, float metallic, float roughness) {
  return addMaterial(scene, std::string(), color, metallic, roughness);
}

Instance& addInstance(Scene& scene, const std::string& name, uint32_t mesh, uint32_t material,
                      const glm::mat4& transform) {
  scene.instances.push_back({name, mesh, material, transform, std::nullopt});
  return scene.instances.back();
}

Instance& addMeshInstance(Scene& scene, const std::string& name, Mesh mesh, uint32_t material,
                          const glm::mat4& transform) {
  const uint32_t meshIndex = addMesh(scene, std::move(mesh), name);
  return addInstance(scene, name, meshIndex, material, transform);
}

Light& addPointLight(Scene& scene, const std::string& name, glm::vec3 position, glm::vec3 color, float intensity) {
  Light& light = scene.lights.emplace_back();
  light.name = name;
  light.type = LightType::Point;
  light.position = position;
  light.color = color;
  light.intensity = intensity;
  return light;
}

Light& addDirectionalLight(Scene& scene, const std::string& name, glm::vec3 direction, float intensity) {
  Light& light = scene.lights.emplace_back();
  light.name = name;
  light.type = LightType::Directional;
  light.direction = glm::normalize(direction);
  light.intensity = intensity;
  return light;
}

glm::mat4 translation(glm::vec3 offset) { return glm::translate(glm::mat4(1.0f), offset); }

}  // namespace spec::scene

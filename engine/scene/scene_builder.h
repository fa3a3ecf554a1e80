#pragma once
// Small helpers for building scenes in code (the built-in scene, test scenes):
// each appends to a Scene and returns the new element's index or reference.
#include <string>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::scene {

uint32_t addMesh(Scene& scene, Mesh mesh, const std::string& name);

// A metallic-roughness material with an opaque base colour and no texture.
uint32_t addMaterial(Scene& scene, const std::string& name, glm::vec3 color, float metallic, float roughness);
uint32_t addMaterial(Scene& scene, glm::vec3 color, float metallic, float roughness);

// The returned reference is valid until the next instance is added.
Instance& addInstance(Scene& scene, const std::string& name, uint32_t mesh, uint32_t material,
                      const glm::mat4& transform);
// addMesh then addInstance, both named `name`.
Instance& addMeshInstance(Scene& scene, const std::string& name, Mesh mesh, uint32_t material,
                          const glm::mat4& transform);

// A point light at `position`, `intensity` in candela, no range limit.
Light& addPointLight(Scene& scene, const std::string& name, glm::vec3 position, glm::vec3 color, float intensity);

// A white directional light travelling along `direction` (normalised here),
// `intensity` in lux. The reference is valid until the next light is added.
Light& addDirectionalLight(Scene& scene, const std::string& name, glm::vec3 direction, float intensity);

glm::mat4 translation(glm::vec3 offset);

}  // namespace spec::scene

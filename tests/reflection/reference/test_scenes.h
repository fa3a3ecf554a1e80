#pragma once
// Small hand-built scenes for the reference renderer's known-answer tests.
// Every mesh is built here so the expected values depend only on this file.
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::reference::test {

// A rectangle in the plane through `center` spanned by the unit vectors
// `right` and `up` (half sizes `halfRight`, `halfUp`), facing right x up.
scene::Mesh makeQuad(glm::vec3 center, glm::vec3 right, glm::vec3 up, float halfRight, float halfUp);

// An axis-aligned box with flat faces (24 vertices), centred at the origin.
scene::Mesh makeBox(glm::vec3 halfExtents);

// A regular octahedron of circumradius `radius` centred at the origin: the
// coarse stand-in mesh whose bounds an analytic sphere is fitted to.
scene::Mesh makeOctahedron(float radius);

scene::Material diffuseMaterial(glm::vec3 albedo);
scene::Material mirrorMaterial(glm::vec3 baseColor);
scene::Material emissiveMaterial(glm::vec3 emission);

// Appends mesh and material and an instance of them; returns the instance index.
uint32_t addInstance(scene::Scene& scene, scene::Mesh mesh, scene::Material material,
                     const glm::mat4& transform = glm::mat4(1.0f),
                     std::optional<scene::ReflectorShape> reflector = std::nullopt);

scene::Light pointLight(glm::vec3 position, float intensity, glm::vec3 color = glm::vec3(1.0f));

scene::Camera lookAt(glm::vec3 eye, glm::vec3 target, float yfovDegrees = 45.0f);

}  // namespace spec::reference::test

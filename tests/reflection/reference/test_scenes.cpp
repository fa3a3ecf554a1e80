#include "test_scenes.h"

#include <cmath>

namespace spec::reference::test {

scene::Mesh makeQuad(glm::vec3 center, glm::vec3 right, glm::vec3 up, float halfRight, float halfUp) {
  const glm::vec3 normal = glm::normalize(glm::cross(right, up));
  scene::Mesh mesh;
  mesh.name = "quad";
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const glm::vec2& c : corners) {
    const glm::vec3 position = center + c.x * halfRight * right + c.y * halfUp * up;
    mesh.vertices.push_back({position, normal, 0.5f * (c + 1.0f)});
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

scene::Mesh makeBox(glm::vec3 halfExtents) {
  scene::Mesh mesh;
  mesh.name = "box";
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      glm::vec3 normal(0.0f);
      normal[axis] = side;
      glm::vec3 right(0.0f), up(0.0f);
      right[(axis + 1) % 3] = 1.0f;
      up[(axis + 2) % 3] = 1.0f;
      if (side < 0.0f) std::swap(right, up);  // keep right x up = normal
      const float halfRight = glm::dot(glm::abs(right), halfExtents);
      const float halfUp = glm::dot(glm::abs(up), halfExtents);
      const scene::Mesh face = makeQuad(normal * halfExtents, right, up, halfRight, halfUp);
      const uint32_t base = uint32_t(mesh.vertices.size());
      mesh.vertices.insert(mesh.vertices.end(), face.vertices.begin(), face.vertices.end());
      for (uint32_t index : face.indices) mesh.indices.push_back(base + index);
    }
  }
  return mesh;
}

scene::Mesh makeOctahedron(float radius) {
  scene::Mesh mesh;
  mesh.name = "octahedron";
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& a : axes) mesh.vertices.push_back({radius * a, a, glm::vec2(0.0f)});
  // Each face joins one of +-x, one of +-y and one of +-z, wound outward.
  for (uint32_t x : {0u, 1u}) {
    for (uint32_t y : {2u, 3u}) {
      for (uint32_t z : {4u, 5u}) {
        const bool outward = (x == 0) == (y == 2) ? (z == 4) : (z == 5);
        if (outward) mesh.indices.insert(mesh.indices.end(), {x, y, z});
        else mesh.indices.insert(mesh.indices.end(), {x, z, y});
      }
    }
  }
  return mesh;
}

scene::Material diffuseMaterial(glm::vec3 albedo) {
  scene::Material material;
  material.name = "diffuse";
  material.baseColorFactor = glm::vec4(albedo, 1.0f);
  material.metallic = 0.0f;
  material.roughness = 1.0f;
  return material;
}

scene::Material mirrorMaterial(glm::vec3 baseColor) {
  scene::Material material;
  material.name = "mirror";
  material.baseColorFactor = glm::vec4(baseColor, 1.0f);
  material.metallic = 1.0f;
  material.roughness = 0.0f;
  return material;
}

scene::Material emissiveMaterial(glm::vec3 emission) {
  scene::Material material = diffuseMaterial(glm::vec3(0.0f));
  material.name = "emissive";
  material.emissive = emission;
  return material;
}

uint32_t addInstance(scene::Scene& scene, scene::Mesh mesh, scene::Material material,
                     const glm::mat4& transform, std::optional<scene::ReflectorShape> reflector) {
  scene::Instance instance;
  instance.name = mesh.name + " " + std::to_string(scene.instances.size());
  instance.mesh = uint32_t(scene.meshes.size());
  instance.material = uint32_t(scene.materials.size());
  instance.transform = transform;
  if (reflector) instance.reflector = scene::Reflector{*reflector, std::nullopt};
  scene.meshes.push_back(std::move(mesh));
  scene.materials.push_back(std::move(material));
  scene.instances.push_back(std::move(instance));
  return uint32_t(scene.instances.size() - 1);
}

scene::Light pointLight(glm::vec3 position, float intensity, glm::vec3 color) {
  scene::Light light;
  light.name = "point";
  light.type = scene::LightType::Point;
  light.position = position;
  light.intensity = intensity;
  light.color = color;
  return light;
}

scene::Camera lookAt(glm::vec3 eye, glm::vec3 target, float yfovDegrees) {
  scene::Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.yfovDegrees = yfovDegrees;
  return camera;
}

}  // namespace spec::reference::test

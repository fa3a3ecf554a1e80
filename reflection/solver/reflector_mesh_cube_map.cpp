// buildCubeMapFromMesh: r and grad r of a star-shaped mesh, by one ray from O
// through every texel centre (triangle_bvh.h: no Embree in the module).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/base/error.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/triangle_bvh.h"

namespace spec::reflection {
namespace {

std::string describe(const glm::vec3& d) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.4f, %.4f, %.4f)", d.x, d.y, d.z);
  return text;
}

}  // namespace

ReflectorCubeMap buildCubeMapFromMesh(const scene::Scene& scene, uint32_t instanceIndex, const glm::vec3& origin,
                                      uint32_t faceSize) {
  if (instanceIndex >= scene.instances.size())
    fail("reflector", "instance " + std::to_string(instanceIndex) + " does not exist");
  const scene::Instance& instance = scene.instances[instanceIndex];
  if (instance.mesh >= scene.meshes.size()) fail(instance.name, "mesh index out of range");
  const scene::Mesh& mesh = scene.meshes[instance.mesh];
  if (mesh.indices.size() < 3 || mesh.indices.size() % 3 != 0)
    fail(instance.name, "reflector mesh has no triangle list");
  for (uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) fail(instance.name, "reflector mesh index out of range");
  }

  // World-space positions and normals of the instance.
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(instance.transform)));
  std::vector<glm::vec3> normals(mesh.vertices.size());
  std::vector<glm::vec3> positions(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    positions[i] = glm::vec3(instance.transform * glm::vec4(mesh.vertices[i].position, 1.0f));
    normals[i] = normalMatrix * mesh.vertices[i].normal;
  }
  const TriangleBvh bvh(std::move(positions), mesh.indices);

  return fillCubeMap(faceSize, origin, [&](const glm::vec3& d) {
    const TriangleHit hit = bvh.intersect(origin, d, 0.0f, INFINITY);
    if (!hit.found) fail(instance.name, "the ray from O towards " + describe(d) + " misses the mesh: O is not enclosed");
    if (bvh.intersect(origin, d, hit.t * (1.0f + 1e-4f) + 1e-6f, INFINITY).found)
      fail(instance.name, "not star-shaped around O: the ray towards " + describe(d) + " meets the surface twice");
    // Smooth normal from the vertex normals; the facet's where they are unusable.
    const uint32_t* corner = &mesh.indices[3 * size_t(hit.triangle)];
    glm::vec3 n = (1.0f - hit.u - hit.v) * normals[corner[0]] + hit.u * normals[corner[1]] + hit.v * normals[corner[2]];
    if (!(glm::dot(n, d) > 1e-3f * glm::length(n))) n = glm::dot(hit.geometricNormal, d) > 0.0f ? hit.geometricNormal : -hit.geometricNormal;
    n = glm::normalize(n);
    const float nd = glm::max(glm::dot(n, d), 1e-4f);
    const glm::vec3 gradient = -hit.t * (n - glm::dot(n, d) * d) / nd;
    return glm::vec4(hit.t, gradient);
  });
}

}  // namespace spec::reflection

#pragma once
// The exact surfaces of a scene's reflectors, shared by the solver (ground truth,
// closed-form evaluation) and the Embree reference (analytic intersection).
// Vulkan-free.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::reflection {

// An ellipsoid {x : |A^T (x - c) / radii| = 1}; a sphere has equal radii.
// The columns of `axes` are its unit, orthogonal principal axes in world space.
struct Ellipsoid {
  glm::vec3 center{0.0f};
  glm::mat3 axes{1.0f};
  glm::vec3 radii{1.0f};
};

// Ray-ellipsoid intersection: the nearest t in (tMin, tMax), or false.
bool intersect(const Ellipsoid& ellipsoid, const glm::vec3& origin, const glm::vec3& direction,
               float tMin, float tMax, float& t);

// Outward unit normal at a point on (or near) the surface.
glm::vec3 normalAt(const Ellipsoid& ellipsoid, const glm::vec3& point);

// One reflector of a scene, with its exact surface.
struct ReflectorSurface {
  uint32_t instance = 0;                 // index into Scene::instances
  scene::ReflectorShape shape = scene::ReflectorShape::Mesh;
  Ellipsoid ellipsoid;                   // Sphere and Ellipsoid shapes: the fitted surface
  glm::vec3 center{0.0f};                // O of the star-shaped parameterisation (world)
};

// The analytic surface fitted to an instance: centre and radii from the node
// transform and the mesh's object-space bounds. Throws spec::Error if the
// transform is singular or sheared (an ellipsoid cannot be fitted).
Ellipsoid fitEllipsoid(const scene::Scene& scene, uint32_t instance);

// Every reflector of the scene, in instance order. A Sphere shape is fitted
// with the mean of the three radii.
std::vector<ReflectorSurface> findReflectors(const scene::Scene& scene);

}  // namespace spec::reflection

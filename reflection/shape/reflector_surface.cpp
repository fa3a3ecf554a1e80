#include "reflection/shape/reflector_surface.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace spec::reflection {

bool intersect(const Ellipsoid& e, const glm::vec3& origin, const glm::vec3& direction, float tMin,
               float tMax, float& t) {
  // In the ellipsoid's unit-sphere frame the ray is o' + t d'; solve |o' + t d'|^2 = 1
  // in double precision (grazing rays lose digits in float).
  const glm::mat3 toLocal = glm::transpose(e.axes);
  const glm::dvec3 o = glm::dvec3(toLocal * (origin - e.center)) / glm::dvec3(e.radii);
  const glm::dvec3 d = glm::dvec3(toLocal * direction) / glm::dvec3(e.radii);
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  const double c = glm::dot(o, o) - 1.0;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0 || a == 0.0) return false;
  const double root = std::sqrt(discriminant);
  // Numerically stable pair of roots.
  const double q = b >= 0.0 ? -(b + root) : -(b - root);
  double t0 = q / a;
  double t1 = q != 0.0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  for (double candidate : {t0, t1}) {
    if (candidate > tMin && candidate < tMax) {
      t = float(candidate);
      return true;
    }
  }
  return false;
}

glm::vec3 normalAt(const Ellipsoid& e, const glm::vec3& point) {
  const glm::vec3 local = glm::transpose(e.axes) * (point - e.center);
  return glm::normalize(e.axes * (local / (e.radii * e.radii)));
}

Ellipsoid fitEllipsoid(const scene::Scene& scene, uint32_t instanceIndex) {
  const scene::Instance& instance = scene.instances.at(instanceIndex);
  const scene::Mesh& mesh = scene.meshes.at(instance.mesh);
  if (mesh.vertices.empty()) fail(instance.name, "reflector mesh has no vertices");
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const scene::Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
  const glm::vec3 halfExtent = 0.5f * (hi - lo);
  const glm::mat3 linear(instance.transform);
  Ellipsoid e;
  e.center = glm::vec3(instance.transform * glm::vec4(0.5f * (lo + hi), 1.0f));
  for (int i = 0; i < 3; ++i) {
    const float scale = glm::length(linear[i]);
    if (!(scale > 0.0f) || !(halfExtent[i] > 0.0f)) fail(instance.name, "reflector has zero extent");
    e.axes[i] = linear[i] / scale;
    e.radii[i] = scale * halfExtent[i];
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (std::abs(glm::dot(e.axes[i], e.axes[j])) > 1e-3f)
        fail(instance.name, "reflector transform is sheared; an ellipsoid cannot be fitted");
    }
  }
  return e;
}

std::vector<ReflectorSurface> findReflectors(const scene::Scene& scene) {
  std::vector<ReflectorSurface> reflectors;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const scene::Instance& instance = scene.instances[i];
    if (!instance.reflector) continue;
    ReflectorSurface surface;
    surface.instance = i;
    surface.shape = instance.reflector->shape;
    surface.ellipsoid = fitEllipsoid(scene, i);
    if (surface.shape == scene::ReflectorShape::Sphere) {
      const glm::vec3 r = surface.ellipsoid.radii;
      surface.ellipsoid.radii = glm::vec3((r.x + r.y + r.z) / 3.0f);
    }
    surface.center = instance.reflector->center.value_or(surface.ellipsoid.center);
    reflectors.push_back(surface);
  }
  return reflectors;
}

}  // namespace spec::reflection

#include "engine/scene/scene_stats.h"

#include <algorithm>
#include <limits>

namespace spec::scene {

void instanceBounds(const Scene& scene, uint32_t instance, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(std::numeric_limits<float>::infinity());
  hi = -lo;
  const Instance& inst = scene.instances.at(instance);
  for (const Vertex& v : scene.meshes.at(inst.mesh).vertices) {
    const glm::vec3 p(inst.transform * glm::vec4(v.position, 1.0f));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

bool reflectorSurroundings(const Scene& scene, float margin, glm::vec3& lo, glm::vec3& hi) {
  glm::vec3 all(std::numeric_limits<float>::infinity()), allHi(-all);
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    if (!scene.instances[i].reflector) continue;
    glm::vec3 a, b;
    instanceBounds(scene, i, a, b);
    all = glm::min(all, a);
    allHi = glm::max(allHi, b);
  }
  if (!(all.x <= allHi.x)) return false;
  const glm::vec3 size = allHi - all;
  const float grow = margin * std::max(size.x, std::max(size.y, size.z));
  lo = all - glm::vec3(grow);
  hi = allHi + glm::vec3(grow);
  return true;
}

SceneStats computeStats(const Scene& scene) {
  SceneStats stats;
  stats.meshes = scene.meshes.size();
  stats.instances = scene.instances.size();
  stats.lights = scene.lights.size();
  stats.cameras = scene.cameras.size();
  stats.boundsMin = glm::vec3(std::numeric_limits<float>::infinity());
  stats.boundsMax = -stats.boundsMin;
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const Mesh& mesh = scene.meshes.at(scene.instances[i].mesh);
    stats.vertices += mesh.vertices.size();
    stats.triangles += mesh.indices.size() / 3;
    if (scene.instances[i].reflector) ++stats.reflectors;
    glm::vec3 lo, hi;
    instanceBounds(scene, i, lo, hi);
    stats.boundsMin = glm::min(stats.boundsMin, lo);
    stats.boundsMax = glm::max(stats.boundsMax, hi);
  }
  return stats;
}

}  // namespace spec::scene

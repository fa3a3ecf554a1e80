#pragma once
// Size figures of a scene, printed by the CLI and checked by tests.
#include <cstdint>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::scene {

struct SceneStats {
  uint64_t meshes = 0;
  uint64_t instances = 0;
  uint64_t vertices = 0;   // over all instances (what is drawn)
  uint64_t triangles = 0;  // over all instances
  uint64_t reflectors = 0;
  uint64_t lights = 0;
  uint64_t cameras = 0;
  // World-space bounds of every instance's vertices; lo > hi when empty.
  glm::vec3 boundsMin{0.0f};
  glm::vec3 boundsMax{0.0f};
};

SceneStats computeStats(const Scene& scene);

// World-space bounds of one instance (lo > hi for an empty mesh).
void instanceBounds(const Scene& scene, uint32_t instance, glm::vec3& lo, glm::vec3& hi);

// The world bounds of every reflector instance together, grown on every side
// by `margin` times their largest side: the surroundings that the reflectors
// show magnified. False (lo, hi untouched) when no reflector has a vertex.
bool reflectorSurroundings(const Scene& scene, float margin, glm::vec3& lo, glm::vec3& hi);

}  // namespace spec::scene

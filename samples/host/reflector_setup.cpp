#include "samples/host/reflector_setup.h"

#include <algorithm>
#include <limits>
#include <string>

#include "engine/base/error.h"
#include "reflection/solver/scene_solve.h"

namespace spec::reflection {

void instanceBounds(const scene::Scene& scene, uint32_t instance, glm::vec3& boundsMin,
                    glm::vec3& boundsMax) {
  if (instance >= scene.instances.size())
    fail("reflector instance " + std::to_string(instance),
         "out of range (" + std::to_string(scene.instances.size()) + " instances)");
  const scene::Instance& placed = scene.instances[instance];
  if (placed.mesh >= scene.meshes.size())
    fail("instance " + std::to_string(instance) + " '" + placed.name + "'",
         "mesh " + std::to_string(placed.mesh) + " out of range");
  boundsMin = glm::vec3(std::numeric_limits<float>::max());
  boundsMax = glm::vec3(std::numeric_limits<float>::lowest());
  for (const scene::Vertex& vertex : scene.meshes[placed.mesh].vertices) {
    const glm::vec3 world = glm::vec3(placed.transform * glm::vec4(vertex.position, 1.0f));
    boundsMin = glm::min(boundsMin, world);
    boundsMax = glm::max(boundsMax, world);
  }
  if (scene.meshes[placed.mesh].vertices.empty()) boundsMin = boundsMax = glm::vec3(placed.transform[3]);
}

ReflectorSetup reflectorSetup(const scene::Scene& scene, const ReflectorSurface& surface,
                              ReflectorModel model) {
  ReflectorSetup setup;
  setup.surface = surface;
  setup.model = std::move(model);
  instanceBounds(scene, surface.instance, setup.boundsMin, setup.boundsMax);
  // A closed-form surface stands for the whole ellipsoid; where the mesh covers
  // only part of it (an open bowl), the solver must not find reflections on the rest.
  const bool analytic = setup.model.evaluation != ReflectorEvaluation::CubeMap;
  if (analytic && setup.model.clip == glm::vec4(0.0f))
    setup.model.clip = clipToBounds(setup.model.ellipsoid, setup.model.origin, setup.boundsMin, setup.boundsMax);
  return setup;
}

std::vector<ReflectorSetup> defaultReflectorSetups(const scene::Scene& scene,
                                                   uint32_t meshCubeFaceSize) {
  std::vector<ReflectorSetup> setups;
  for (const ReflectorSurface& surface : findReflectors(scene))
    setups.push_back(
        reflectorSetup(scene, surface, reflectorModel(scene, surface, meshCubeFaceSize)));
  return setups;
}

bool boundsOnScreen(const glm::mat4& viewProjection, const glm::vec3& boundsMin,
                    const glm::vec3& boundsMax) {
  // Count, per clip plane, the corners outside it; all 8 outside one plane: culled.
  int outside[6] = {0, 0, 0, 0, 0, 0};
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? boundsMax.x : boundsMin.x,
                      (corner & 2) ? boundsMax.y : boundsMin.y,
                      (corner & 4) ? boundsMax.z : boundsMin.z);
    const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
    outside[0] += c.x < -c.w;
    outside[1] += c.x > c.w;
    outside[2] += c.y < -c.w;
    outside[3] += c.y > c.w;
    outside[4] += c.z < 0.0f;
    outside[5] += c.z > c.w;
  }
  return std::none_of(std::begin(outside), std::end(outside), [](int n) { return n == 8; });
}

}  // namespace spec::reflection

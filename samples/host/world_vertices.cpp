#include "samples/host/world_vertices.h"

#include <limits>
#include <string>

#include "engine/base/error.h"

namespace spec::reflection {

WorldVertexLayout worldVertexLayout(const scene::Scene& scene) {
  WorldVertexLayout layout;
  uint64_t count = 0;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const scene::Instance& instance = scene.instances[i];
    if (instance.mesh >= scene.meshes.size())
      fail("instance " + std::to_string(i) + " '" + instance.name + "'",
           "mesh " + std::to_string(instance.mesh) + " out of range (" +
               std::to_string(scene.meshes.size()) + " meshes)");
    layout.instanceBase.push_back(uint32_t(count));
    count += scene.meshes[instance.mesh].vertices.size();
    if (count > std::numeric_limits<uint32_t>::max())
      fail("scene", "more than 2^32 - 1 world vertices");
  }
  layout.count = uint32_t(count);
  return layout;
}

std::vector<glm::vec4> worldPositions(const scene::Scene& scene, const WorldVertexLayout& layout) {
  std::vector<glm::vec4> positions;
  positions.reserve(layout.count);
  for (const scene::Instance& instance : scene.instances) {
    for (const scene::Vertex& vertex : scene.meshes[instance.mesh].vertices) {
      glm::vec4 world = instance.transform * glm::vec4(vertex.position, 1.0f);
      positions.push_back(glm::vec4(glm::vec3(world) / world.w, 1.0f));
    }
  }
  return positions;
}

}  // namespace spec::reflection

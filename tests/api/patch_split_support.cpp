#include "tests/api/patch_split_support.h"

#include <algorithm>

namespace spec::api_test {

MeshSplit splitMesh(const scene::Mesh& mesh, glm::vec3 origin) {
  MeshSplit s;
  float size = 0.0f;
  for (const scene::Vertex& v : mesh.vertices) {
    s.positions.insert(s.positions.end(), {v.position.x, v.position.y, v.position.z});
    size = std::max(size, glm::length(v.position - origin));
  }
  s.split = reflection::api::splitIntoPatches(s.positions.data(), uint32_t(mesh.vertices.size()),
                                              mesh.indices.data(), uint32_t(mesh.indices.size()), size);
  return s;
}

}  // namespace spec::api_test

#include "engine/scene/mesh_tools.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace spec::scene {

void computeVertexNormals(Mesh& mesh) {
  // In double: the cross products of finite float positions (up to 3.4e38)
  // overflow float, but not double, so every normal comes out finite and unit.
  std::vector<glm::dvec3> sums(mesh.vertices.size(), glm::dvec3(0.0));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::dvec3 pa(mesh.vertices[a].position);
    const glm::dvec3 weighted =
        glm::cross(glm::dvec3(mesh.vertices[b].position) - pa, glm::dvec3(mesh.vertices[c].position) - pa);
    sums[a] += weighted;
    sums[b] += weighted;
    sums[c] += weighted;
  }
  for (size_t i = 0; i < sums.size(); ++i) {
    const double length = glm::length(sums[i]);
    mesh.vertices[i].normal = length > 0.0 ? glm::vec3(sums[i] / length) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

namespace {

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    return size_t(uint64_t(k.x) * 73856093u ^ uint64_t(k.y) * 19349663u ^ uint64_t(k.z) * 83492791u);
  }
};

}  // namespace

void weldVertices(Mesh& mesh, float tolerance) {
  // Cells of twice the tolerance: two points within tolerance lie in the same
  // or in neighbouring cells, so a 27-cell search finds every candidate.
  const float cell = 2.0f * tolerance;
  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> grid;
  std::vector<Vertex> merged;
  std::vector<glm::vec3> normalSums;
  std::vector<uint32_t> remap(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vertex& v = mesh.vertices[i];
    const CellKey key{int64_t(std::floor(v.position.x / cell)),
                      int64_t(std::floor(v.position.y / cell)),
                      int64_t(std::floor(v.position.z / cell))};
    uint32_t found = std::numeric_limits<uint32_t>::max();
    for (int64_t dx = -1; dx <= 1 && found == std::numeric_limits<uint32_t>::max(); ++dx)
      for (int64_t dy = -1; dy <= 1 && found == std::numeric_limits<uint32_t>::max(); ++dy)
        for (int64_t dz = -1; dz <= 1 && found == std::numeric_limits<uint32_t>::max(); ++dz) {
          auto it = grid.find({key.x + dx, key.y + dy, key.z + dz});
          if (it == grid.end()) continue;
          for (uint32_t candidate : it->second) {
            if (glm::length(merged[candidate].position - v.position) <= tolerance) {
              found = candidate;
              break;
            }
          }
        }
    if (found == std::numeric_limits<uint32_t>::max()) {
      found = uint32_t(merged.size());
      merged.push_back(v);
      normalSums.push_back(glm::vec3(0.0f));
      grid[key].push_back(found);
    }
    normalSums[found] += v.normal;
    remap[i] = found;
  }
  for (size_t i = 0; i < merged.size(); ++i) {
    const float length = glm::length(normalSums[i]);
    if (length > 0.0f) merged[i].normal = normalSums[i] / length;
  }
  std::vector<uint32_t> indices;
  indices.reserve(mesh.indices.size());
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]],
                   c = remap[mesh.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    indices.insert(indices.end(), {a, b, c});
  }
  mesh.vertices = std::move(merged);
  mesh.indices = std::move(indices);
}

void meshBounds(const Mesh& mesh, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (const Vertex& v : mesh.vertices) {
    lo = glm::min(lo, v.position);
    hi = glm::max(hi, v.position);
  }
}

}  // namespace spec::scene

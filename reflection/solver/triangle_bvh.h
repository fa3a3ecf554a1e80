#pragma once
// Single rays against one triangle mesh on the CPU, through a bounding-volume
// hierarchy: what the mesh reflector's cube-map builder casts (rays from O).
// Not Embree: Embree stays in the reference renderer, so the module builds and
// runs without it.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace spec::reflection {

struct TriangleHit {
  bool found = false;
  float t = 0.0f;
  uint32_t triangle = 0;
  float u = 0.0f, v = 0.0f;        // barycentric weights of corners 1 and 2
  glm::vec3 geometricNormal{0.0f};  // (p1 - p0) x (p2 - p0), not normalised
};

class TriangleBvh {
 public:
  // `indices`: a triangle list into `positions` (checked by the caller).
  TriangleBvh(std::vector<glm::vec3> positions, std::vector<uint32_t> indices);

  // The closest hit with t in (tNear, tFar) along origin + t direction. The
  // intersection is computed in double precision and a point on an edge or a
  // vertex belongs to every triangle sharing it, so a ray cannot slip between
  // two neighbours.
  TriangleHit intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear,
                        float tFar) const;

 private:
  struct Node {
    glm::vec3 lo{0.0f}, hi{0.0f};
    uint32_t first = 0;  // leaf: first entry of order_; inner: index of the left child
    uint32_t count = 0;  // leaf: triangle count; inner: 0 (children at first, first + 1)
  };
  void build(uint32_t node, uint32_t begin, uint32_t end);

  std::vector<glm::vec3> positions_;
  std::vector<uint32_t> indices_;
  std::vector<uint32_t> order_;  // triangle indices, grouped by leaf
  std::vector<Node> nodes_;
};

}  // namespace spec::reflection

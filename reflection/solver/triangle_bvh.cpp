#include "reflection/solver/triangle_bvh.h"

#include <algorithm>
#include <cmath>

namespace spec::reflection {
namespace {

constexpr uint32_t kLeafSize = 4;
// Barycentric slack: edges and vertices are shared (watertight in practice).
constexpr double kEdgeTolerance = 1e-9;

bool hitsBox(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& origin,
             const glm::vec3& direction, float tNear, float tFar) {
  float t0 = tNear, t1 = tFar;
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] == 0.0f) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return false;
      continue;
    }
    const float inverse = 1.0f / direction[axis];
    float a = (lo[axis] - origin[axis]) * inverse;
    float b = (hi[axis] - origin[axis]) * inverse;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

TriangleBvh::TriangleBvh(std::vector<glm::vec3> positions, std::vector<uint32_t> indices)
    : positions_(std::move(positions)), indices_(std::move(indices)) {
  const uint32_t triangles = uint32_t(indices_.size() / 3);
  order_.resize(triangles);
  for (uint32_t i = 0; i < triangles; ++i) order_[i] = i;
  nodes_.reserve(2 * size_t(triangles / kLeafSize + 1));
  nodes_.emplace_back();
  if (triangles > 0) build(0, 0, triangles);
}

void TriangleBvh::build(uint32_t node, uint32_t begin, uint32_t end) {
  glm::vec3 lo(INFINITY), hi(-INFINITY), centreLo(INFINITY), centreHi(-INFINITY);
  for (uint32_t i = begin; i < end; ++i) {
    glm::vec3 centre(0.0f);
    for (int c = 0; c < 3; ++c) {
      const glm::vec3& p = positions_[indices_[3 * size_t(order_[i]) + c]];
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      centre += p / 3.0f;
    }
    centreLo = glm::min(centreLo, centre);
    centreHi = glm::max(centreHi, centre);
  }
  // A little slack, so rays along a face of the box are not culled by rounding.
  const glm::vec3 pad = 1e-5f * (hi - lo) + 1e-7f;
  nodes_[node].lo = lo - pad;
  nodes_[node].hi = hi + pad;
  if (end - begin <= kLeafSize) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  // Median split along the widest extent of the triangle centres.
  const glm::vec3 extent = centreHi - centreLo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const uint32_t middle = begin + (end - begin) / 2;
  const auto centreOf = [&](uint32_t triangle) {
    const uint32_t* corner = &indices_[3 * size_t(triangle)];
    return positions_[corner[0]][axis] + positions_[corner[1]][axis] + positions_[corner[2]][axis];
  };
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return centreOf(a) < centreOf(b); });
  const uint32_t left = uint32_t(nodes_.size());
  nodes_[node].first = left;
  nodes_[node].count = 0;
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, begin, middle);
  build(left + 1, middle, end);
}

TriangleHit TriangleBvh::intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear,
                                   float tFar) const {
  TriangleHit best;
  if (order_.empty()) return best;
  const glm::dvec3 o(origin), d(direction);
  double bestT = tFar;
  uint32_t stack[64];
  uint32_t depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (!hitsBox(node.lo, node.hi, origin, direction, tNear, float(bestT))) continue;
    if (node.count == 0) {
      stack[depth++] = node.first;
      stack[depth++] = node.first + 1;
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const uint32_t* corner = &indices_[3 * size_t(order_[i])];
      const glm::dvec3 p0(positions_[corner[0]]);
      const glm::dvec3 e1 = glm::dvec3(positions_[corner[1]]) - p0;
      const glm::dvec3 e2 = glm::dvec3(positions_[corner[2]]) - p0;
      // Moller-Trumbore.
      const glm::dvec3 p = glm::cross(d, e2);
      const double determinant = glm::dot(e1, p);
      if (std::abs(determinant) < 1e-300) continue;
      const double inverse = 1.0 / determinant;
      const glm::dvec3 s = o - p0;
      const double u = glm::dot(s, p) * inverse;
      if (u < -kEdgeTolerance || u > 1.0 + kEdgeTolerance) continue;
      const glm::dvec3 q = glm::cross(s, e1);
      const double v = glm::dot(d, q) * inverse;
      if (v < -kEdgeTolerance || u + v > 1.0 + kEdgeTolerance) continue;
      const double t = glm::dot(e2, q) * inverse;
      if (!(t > double(tNear)) || !(t < bestT)) continue;
      bestT = t;
      best.found = true;
      best.t = float(t);
      best.triangle = order_[i];
      best.u = float(u);
      best.v = float(v);
      best.geometricNormal = glm::vec3(glm::cross(e1, e2));
    }
  }
  return best;
}

}  // namespace spec::reflection

#pragma once
// Geometric checks on meshes shared by the scene tests (double precision, CPU).
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::scene::checks {

// Directed edges that have no reverse twin, or appear more than once: zero for
// a closed, consistently oriented, manifold mesh.
inline size_t unmatchedEdges(const Mesh& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) ++directed[{mesh.indices[t + e], mesh.indices[t + (e + 1) % 3]}];
  size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++bad;
  }
  return bad;
}

// Volume enclosed by a closed mesh, positive when its faces are wound outward.
inline double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position);
    const glm::dvec3 b(mesh.vertices[mesh.indices[t + 1]].position);
    const glm::dvec3 c(mesh.vertices[mesh.indices[t + 2]].position);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

// Geometric (face) normal of triangle t, not normalised.
inline glm::dvec3 faceNormal(const Mesh& mesh, size_t t) {
  const glm::dvec3 a(mesh.vertices[mesh.indices[3 * t]].position);
  const glm::dvec3 b(mesh.vertices[mesh.indices[3 * t + 1]].position);
  const glm::dvec3 c(mesh.vertices[mesh.indices[3 * t + 2]].position);
  return glm::cross(b - a, c - a);
}

// Ray parameters t > 0 of every triangle the ray crosses (Möller-Trumbore).
inline std::vector<double> rayHits(const Mesh& mesh, glm::dvec3 origin, glm::dvec3 direction) {
  std::vector<double> hits;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[t]].position);
    const glm::dvec3 e1 = glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position) - a;
    const glm::dvec3 e2 = glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position) - a;
    const glm::dvec3 p = glm::cross(direction, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-18) continue;
    const glm::dvec3 s = origin - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double hit = glm::dot(e2, q) / det;
    if (hit > 0.0) hits.push_back(hit);
  }
  return hits;
}

// Distance from a point to triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
inline double pointTriangleDistance(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1.0 / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// Smallest distance from a point to a mesh placed by `transform`.
inline double distanceToMesh(const Mesh& mesh, const glm::mat4& transform, glm::dvec3 point) {
  double best = 1e300;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::dvec3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = glm::dvec3(transform * glm::vec4(mesh.vertices[mesh.indices[t + k]].position, 1.0f));
    best = std::min(best, pointTriangleDistance(point, v[0], v[1], v[2]));
  }
  return best;
}

}  // namespace spec::scene::checks

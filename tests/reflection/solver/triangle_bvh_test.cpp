// The CPU ray caster of the mesh cube-map builder: closest hits, misses, and
// rays through shared edges and vertices, which must not slip between the
// triangles that share them (the builder refuses a mesh such a ray "misses").
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "reflection/solver/triangle_bvh.h"

namespace spec::testing {
namespace {

using reflection::TriangleBvh;

// The unit octahedron: 6 vertices on the axes, 8 faces, outward winding.
TriangleBvh octahedron(float scale = 1.0f) {
  std::vector<glm::vec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (glm::vec3& p : v) p *= scale;
  std::vector<uint32_t> i = {0, 2, 4, 4, 2, 1, 1, 2, 5, 5, 2, 0, 4, 3, 0, 1, 3, 4, 5, 3, 1, 0, 3, 5};
  return TriangleBvh(v, i);
}

TEST(TriangleBvh, RaysFromInsideHitOnceThroughFacesEdgesAndVertices) {
  const TriangleBvh bvh = octahedron();
  const glm::vec3 directions[] = {
      glm::normalize(glm::vec3(1, 1, 1)),   // a face centre
      glm::normalize(glm::vec3(1, 1, 0)),   // the edge between two faces
      glm::vec3(0, 1, 0),                   // a vertex shared by four faces
      glm::normalize(glm::vec3(0.3f, -0.2f, -0.9f))};
  for (const glm::vec3& d : directions) {
    const reflection::TriangleHit hit = bvh.intersect(glm::vec3(0.0f), d, 0.0f, INFINITY);
    ASSERT_TRUE(hit.found) << d.x << "," << d.y << "," << d.z;
    // The plane |x| + |y| + |z| = 1 of the face it meets.
    EXPECT_NEAR(hit.t * (std::abs(d.x) + std::abs(d.y) + std::abs(d.z)), 1.0f, 1e-6f);
    EXPECT_FALSE(bvh.intersect(glm::vec3(0.0f), d, hit.t * 1.0001f, INFINITY).found);
  }
}

TEST(TriangleBvh, ClosestHitAndMisses) {
  // Many small octahedra in a row along x: the BVH has inner nodes to cull.
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  const uint32_t faces[] = {0, 2, 4, 4, 2, 1, 1, 2, 5, 5, 2, 0, 4, 3, 0, 1, 3, 4, 5, 3, 1, 0, 3, 5};
  for (int k = 0; k < 20; ++k) {
    const uint32_t base = uint32_t(positions.size());
    const glm::vec3 c(float(k), 0.0f, 0.0f);
    for (const glm::vec3& p : {glm::vec3(0.3f, 0, 0), glm::vec3(-0.3f, 0, 0), glm::vec3(0, 0.3f, 0),
                               glm::vec3(0, -0.3f, 0), glm::vec3(0, 0, 0.3f), glm::vec3(0, 0, -0.3f)})
      positions.push_back(c + p);
    for (uint32_t f : faces) indices.push_back(base + f);
  }
  const TriangleBvh bvh(positions, indices);
  const reflection::TriangleHit first =
      bvh.intersect(glm::vec3(-5, 0.01f, 0.02f), glm::vec3(1, 0, 0), 0.0f, INFINITY);
  ASSERT_TRUE(first.found);
  EXPECT_NEAR(first.t, 5.0f - 0.3f + 0.03f, 1e-4f);  // the first octahedron's near face
  const reflection::TriangleHit seventh =
      bvh.intersect(glm::vec3(6.5f, 0, 0), glm::vec3(1, 0, 0), 0.0f, INFINITY);
  ASSERT_TRUE(seventh.found);
  EXPECT_NEAR(seventh.t, 0.2f, 1e-5f);
  EXPECT_FALSE(bvh.intersect(glm::vec3(-5, 1, 0), glm::vec3(1, 0, 0), 0.0f, INFINITY).found);
  EXPECT_FALSE(bvh.intersect(glm::vec3(-5, 0, 0), glm::vec3(1, 0, 0), 0.0f, 4.0f).found);
  EXPECT_FALSE(bvh.intersect(glm::vec3(-5, 0, 0), glm::vec3(-1, 0, 0), 0.0f, INFINITY).found);
}

}  // namespace
}  // namespace spec::testing

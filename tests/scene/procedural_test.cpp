#include "engine/scene/procedural.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/mesh_tools.h"
#include "tests/scene/mesh_checks.h"

namespace spec::scene {
namespace {

using checks::faceNormal;
using checks::rayHits;
using checks::signedVolume;
using checks::unmatchedEdges;

// Every vertex normal is unit length and on the front side of each triangle
// using it: the winding is counter-clockwise seen from where normals point.
void expectNormalsAgreeWithWinding(const Mesh& mesh) {
  for (const Vertex& v : mesh.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
  size_t disagreeing = 0;
  for (size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    const glm::dvec3 n = glm::normalize(faceNormal(mesh, t));
    for (int k = 0; k < 3; ++k)
      if (glm::dot(n, glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].normal)) <= 0.0) ++disagreeing;
  }
  EXPECT_EQ(disagreeing, 0u) << mesh.name;
}

// Vertex normals point away from `center` (holds for convex and star-shaped meshes).
void expectNormalsPointAwayFrom(const Mesh& mesh, glm::vec3 center) {
  size_t inward = 0;
  for (const Vertex& v : mesh.vertices)
    if (glm::dot(v.normal, v.position - center) <= 0.0f) ++inward;
  EXPECT_EQ(inward, 0u) << mesh.name;
}

TEST(Procedural, PlaneCountsAndFacing) {
  const Mesh plane = makePlane(2.0f, 4);
  EXPECT_EQ(plane.vertices.size(), 25u);
  EXPECT_EQ(plane.indices.size(), 4u * 4u * 6u);
  for (size_t t = 0; t < plane.indices.size() / 3; ++t) {
    const glm::dvec3 n = faceNormal(plane, t);
    EXPECT_GT(n.y, 0.0);
    EXPECT_NEAR(glm::length(n), 2.0 * (0.5 * 0.5 / 2.0), 1e-6);  // twice the area
  }
  glm::vec3 lo, hi;
  meshBounds(plane, lo, hi);
  EXPECT_FLOAT_EQ(lo.x, -1.0f);
  EXPECT_FLOAT_EQ(hi.z, 1.0f);
}

TEST(Procedural, BoxIsClosedWithOutwardFaces) {
  const Mesh box = makeBox({1.0f, 2.0f, 3.0f});
  EXPECT_EQ(box.vertices.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  expectNormalsAgreeWithWinding(box);
  expectNormalsPointAwayFrom(box, glm::vec3(0.0f));
  EXPECT_NEAR(signedVolume(box), 2.0 * 4.0 * 6.0, 1e-4);
}

TEST(Procedural, UvSphereCountsNormalsAndVolume) {
  const Mesh sphere = makeUvSphere(2.0f, 32, 16);
  EXPECT_EQ(sphere.vertices.size(), 33u * 17u);
  EXPECT_EQ(sphere.indices.size() / 3, 2u * 32u * 15u);
  for (const Vertex& v : sphere.vertices) {
    EXPECT_NEAR(glm::length(v.position), 2.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(v.normal, v.position / 2.0f), 1.0f, 1e-5f);
  }
  expectNormalsAgreeWithWinding(sphere);
  Mesh welded = sphere;  // the UV seam and poles duplicate positions
  weldVertices(welded, 1e-5f);
  EXPECT_EQ(unmatchedEdges(welded), 0u);
  const double exact = 4.0 / 3.0 * M_PI * 8.0;
  EXPECT_NEAR(signedVolume(sphere), exact, 0.02 * exact);  // inscribed polyhedron
}

TEST(Procedural, TorusCountsNormalsAndVolume) {
  const Mesh torus = makeTorus(1.0f, 0.25f, 48, 24);
  EXPECT_EQ(torus.vertices.size(), 49u * 25u);
  EXPECT_EQ(torus.indices.size() / 3, 2u * 48u * 24u);
  for (const Vertex& v : torus.vertices) {
    const glm::vec3 ring = glm::normalize(glm::vec3(v.position.x, 0.0f, v.position.z));
    EXPECT_NEAR(glm::length(v.position - ring), 0.25f, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, v.position - ring), 0.0f);
  }
  expectNormalsAgreeWithWinding(torus);
  Mesh welded = torus;
  weldVertices(welded, 1e-5f);
  EXPECT_EQ(unmatchedEdges(welded), 0u);
  const double exact = 2.0 * M_PI * M_PI * 1.0 * 0.25 * 0.25;
  EXPECT_NEAR(signedVolume(torus), exact, 0.02 * exact);
}

TEST(Procedural, BadArgumentsAreErrors) {
  EXPECT_THROW(makePlane(0.0f, 1), Error);
  EXPECT_THROW(makePlane(1.0f, 0), Error);
  EXPECT_THROW(makeBox({1.0f, -1.0f, 1.0f}), Error);
  EXPECT_THROW(makeUvSphere(NAN, 8, 4), Error);
  EXPECT_THROW(makeUvSphere(1.0f, 2, 4), Error);
  EXPECT_THROW(makeTorus(1.0f, 1.5f, 8, 8), Error);
  EXPECT_THROW(makeTeapot(0), Error);
}

TEST(Teapot, PartsHaveExpectedSize) {
  const uint32_t n = 8;
  const Teapot teapot = makeTeapot(n);
  // 24 body patches (8 body, 4 lid, 4 bottom, 4 ring, 4 disc), 2n^2 triangles
  // each, minus the n triangles per patch that collapse at the bottom pole and
  // at the centre of the disc.
  EXPECT_EQ(teapot.body.indices.size() / 3, 24u * 2u * n * n - 8u * n);
  EXPECT_EQ(teapot.knob.indices.size() / 3, 4u * 2u * n * n - 4u * n);
  EXPECT_EQ(teapot.handle.indices.size() / 3, 4u * 2u * n * n);
  EXPECT_EQ(teapot.spout.indices.size() / 3, 4u * 2u * n * n);
  glm::vec3 lo, hi;
  meshBounds(teapot.body, lo, hi);
  EXPECT_NEAR(lo.y, 0.0f, 1e-6f);
  EXPECT_NEAR(hi.y, 2.7f, 1e-5f);   // the disc capping the lid at the knob's neck
  EXPECT_NEAR(hi.x, 2.0f, 1e-3f);   // widest radius
  meshBounds(teapot.knob, lo, hi);
  EXPECT_NEAR(hi.y, 3.15f, 1e-5f);
  meshBounds(teapot.spout, lo, hi);
  EXPECT_GT(hi.x, 3.3f);  // the spout tip points along +X, inside its control hull
  EXPECT_LT(hi.x, 3.525f);
  meshBounds(teapot.handle, lo, hi);
  EXPECT_LT(lo.x, -2.8f);  // the handle is on -X
}

TEST(Teapot, BodyIsWatertightAndOutward) {
  const Teapot teapot = makeTeapot(8);
  EXPECT_EQ(unmatchedEdges(teapot.body), 0u);
  // Euler characteristic of a sphere-like closed surface.
  const int64_t v = int64_t(teapot.body.vertices.size());
  const int64_t f = int64_t(teapot.body.indices.size() / 3);
  EXPECT_EQ(v - 3 * f / 2 + f, 2);
  EXPECT_GT(signedVolume(teapot.body), 0.0);
  expectNormalsPointAwayFrom(teapot.body, teapotBodyCenter());
}

TEST(Teapot, NormalsAreUnitAndAgreeWithWinding) {
  const Teapot teapot = makeTeapot(8);
  expectNormalsAgreeWithWinding(teapot.body);
  expectNormalsAgreeWithWinding(teapot.knob);
  expectNormalsAgreeWithWinding(teapot.handle);
  expectNormalsAgreeWithWinding(teapot.spout);
}

TEST(Teapot, PolesHaveAxisNormals) {
  const Teapot teapot = makeTeapot(8);
  for (const Vertex& vertex : teapot.body.vertices) {
    if (glm::length(glm::vec2(vertex.position.x, vertex.position.z)) > 1e-6f) continue;
    const float expectedY = vertex.position.y < 1.0f ? -1.0f : 1.0f;  // bottom or disc centre
    EXPECT_NEAR(vertex.normal.y, expectedY, 1e-3f);
  }
  for (const Vertex& vertex : teapot.knob.vertices) {
    if (glm::length(glm::vec2(vertex.position.x, vertex.position.z)) < 1e-6f) {
      EXPECT_NEAR(vertex.normal.y, 1.0f, 1e-3f);
    }
  }
}

// How many of `rays` random rays from `center` do not meet the mesh exactly once.
int raysNotHittingOnce(const Mesh& mesh, glm::dvec3 center, int rays) {
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian;
  int wrong = 0;
  for (int ray = 0; ray < rays; ++ray) {
    const glm::dvec3 direction =
        glm::normalize(glm::dvec3(gaussian(random), gaussian(random), gaussian(random)));
    std::vector<double> hits = rayHits(mesh, center, direction);
    // A ray through a shared edge reports both triangles at the same distance.
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-9; }),
               hits.end());
    if (hits.size() != 1) ++wrong;
  }
  return wrong;
}

// Every ray from the centre meets the body once, at a coarse and at the
// built-in scene's tessellation.
class TeapotStarShape : public ::testing::TestWithParam<uint32_t> {};

TEST_P(TeapotStarShape, EveryRayFromTheCenterHitsTheBodyOnce) {
  const Teapot teapot = makeTeapot(GetParam());
  EXPECT_EQ(raysNotHittingOnce(teapot.body, glm::dvec3(teapotBodyCenter()), 300), 0);
}

// The check can fail: from a point just under the lid, rays that leave
// through the ring between lid and body cross the lid's rim first.
TEST(TeapotStarShapeCheck, PointUnderTheLidIsNotAStarCenter) {
  const Teapot teapot = makeTeapot(8);
  EXPECT_GT(raysNotHittingOnce(teapot.body, glm::dvec3(0.0, 2.6, 0.0), 300), 0);
}

INSTANTIATE_TEST_SUITE_P(Tessellations, TeapotStarShape, ::testing::Values(4u, 24u));

}  // namespace
}  // namespace spec::scene

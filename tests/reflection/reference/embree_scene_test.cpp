// The Embree scene's hit records: barycentric interpolation of world-space
// vertex normals and uvs, the geometric normal on the front side (also under
// a mirroring transform), and occlusion limited to the ray segment.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "reflection/reference/embree_scene.h"
#include "test_scenes.h"

namespace spec::reference {
namespace {

constexpr float kInfinity = INFINITY;

scene::Scene oneTriangle(const glm::mat4& transform) {
  scene::Mesh mesh;
  mesh.name = "triangle";
  mesh.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}},
                   {{1, 0, 0}, glm::normalize(glm::vec3(1, 0, 1)), {1, 0}},
                   {{0, 1, 0}, glm::normalize(glm::vec3(0, 1, 1)), {0, 1}}};
  mesh.indices = {0, 1, 2};
  scene::Scene scene;
  test::addInstance(scene, mesh, test::diffuseMaterial({1, 1, 1}), transform);
  return scene;
}

void expectNear(const glm::vec3& actual, const glm::vec3& expected) {
  EXPECT_LT(glm::length(actual - expected), 1e-5f) << actual.x << " " << actual.y << " " << actual.z;
}

TEST(ReferenceEmbreeScene, HitInterpolatesNormalsAndUvs) {
  const scene::Scene scene = oneTriangle(glm::mat4(1.0f));
  const EmbreeScene embree(scene, 1);
  SurfaceHit hit;
  ASSERT_TRUE(embree.intersect({0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-6f);
  EXPECT_EQ(hit.instance, 0u);
  expectNear(hit.position, {0.25f, 0.25f, 0.0f});
  expectNear(hit.geometricNormal, {0, 0, 1});
  const scene::Mesh& mesh = scene.meshes[0];
  expectNear(hit.shadingNormal, glm::normalize(0.5f * mesh.vertices[0].normal + 0.25f * mesh.vertices[1].normal +
                                               0.25f * mesh.vertices[2].normal));
  EXPECT_NEAR(hit.uv.x, 0.25f, 1e-6f);
  EXPECT_NEAR(hit.uv.y, 0.25f, 1e-6f);
  // From behind, the same front-side normals: turning them is the shader's job.
  ASSERT_TRUE(embree.intersect({0.25f, 0.25f, -1.0f}, {0, 0, 1}, 0.0f, kInfinity, hit));
  expectNear(hit.geometricNormal, {0, 0, 1});
  // tNear and tFar bound the hit.
  EXPECT_FALSE(embree.intersect({0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0.0f, 0.9f, hit));
  EXPECT_FALSE(embree.intersect({0.25f, 0.25f, 1.0f}, {0, 0, -1}, 1.1f, kInfinity, hit));
  EXPECT_FALSE(embree.intersect({0.9f, 0.9f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));  // outside
}

TEST(ReferenceEmbreeScene, MirroringTransformKeepsTheFrontSide) {
  // x -> -x turns the counter-clockwise triangle clockwise in world space, but
  // its front (the side its normals face) is still +Z.
  const scene::Scene scene = oneTriangle(glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f}));
  const EmbreeScene embree(scene, 1);
  SurfaceHit hit;
  ASSERT_TRUE(embree.intersect({-0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0.0f, kInfinity, hit));
  expectNear(hit.geometricNormal, {0, 0, 1});
  const glm::vec3 n1 = glm::normalize(glm::vec3(-1, 0, 1)), n2 = glm::normalize(glm::vec3(0, 1, 1));
  expectNear(hit.shadingNormal, glm::normalize(0.5f * glm::vec3(0, 0, 1) + 0.25f * n1 + 0.25f * n2));
}

TEST(ReferenceEmbreeScene, OcclusionIsLimitedToTheSegment) {
  const EmbreeScene embree(oneTriangle(glm::mat4(1.0f)), 1);
  EXPECT_TRUE(embree.occluded({0.25f, 0.25f, 1.0f}, {0, 0, -1}, 2.0f));
  EXPECT_FALSE(embree.occluded({0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0.5f));
  EXPECT_FALSE(embree.occluded({0.25f, 0.25f, 1.0f}, {0, 0, 1}, kInfinity));
}

TEST(ReferenceEmbreeScene, AnalyticSphereHitHasTheExactNormal) {
  scene::Scene scene;
  test::addInstance(scene, test::makeOctahedron(2.0f), test::mirrorMaterial({1, 1, 1}),
                    glm::translate(glm::mat4(1.0f), {1.0f, 0.0f, 0.0f}), scene::ReflectorShape::Sphere);
  const EmbreeScene embree(scene, 1);
  EXPECT_TRUE(embree.isReflector(0));
  SurfaceHit hit;
  const glm::vec3 direction = glm::normalize(glm::vec3(-0.3f, -0.2f, -1.0f));
  ASSERT_TRUE(embree.intersect({1.5f, 0.8f, 5.0f}, direction, 0.0f, kInfinity, hit));
  EXPECT_NEAR(glm::length(hit.position - glm::vec3(1, 0, 0)), 2.0f, 1e-5f);
  expectNear(hit.geometricNormal, glm::normalize(hit.position - glm::vec3(1, 0, 0)));
  expectNear(hit.shadingNormal, hit.geometricNormal);
  EXPECT_TRUE(embree.occluded({1.0f, 0.0f, 5.0f}, {0, 0, -1}, kInfinity));
  EXPECT_FALSE(embree.occluded({1.0f, 0.0f, 5.0f}, {0, 0, -1}, 2.9f));  // stops short of z = 2
}

}  // namespace
}  // namespace spec::reference

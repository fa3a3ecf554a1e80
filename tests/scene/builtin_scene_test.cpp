#include "engine/scene/builtin_scene.h"

#include <random>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "engine/scene/scene_stats.h"
#include "tests/scene/mesh_checks.h"

namespace spec::scene {
namespace {

const Instance& findInstance(const Scene& scene, const std::string& name) {
  for (const Instance& instance : scene.instances)
    if (instance.name == name) return instance;
  throw std::runtime_error("no instance " + name);
}

TEST(BuiltinScene, IsWellFormed) {
  const Scene scene = makeBuiltinScene();
  for (const Instance& instance : scene.instances) {
    ASSERT_LT(instance.mesh, scene.meshes.size()) << instance.name;
    ASSERT_LT(instance.material, scene.materials.size()) << instance.name;
    const Mesh& mesh = scene.meshes[instance.mesh];
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    for (uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size()) << mesh.name;
    for (const Vertex& v : mesh.vertices) ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f) << mesh.name;
  }
}

TEST(BuiltinScene, TriangleCountInRange) {
  const SceneStats stats = computeStats(makeBuiltinScene());
  EXPECT_GE(stats.triangles, 50000u);
  EXPECT_LE(stats.triangles, 150000u);
  EXPECT_EQ(stats.reflectors, 1u);
  // The room spans 6 m across, the floor is at y = 0.
  EXPECT_NEAR(stats.boundsMin.y, 0.0f, 1e-5f);
  EXPECT_NEAR(stats.boundsMax.x - stats.boundsMin.x, 6.0f, 1e-4f);
}

TEST(BuiltinScene, TeapotBodyIsTheMirrorReflector) {
  const Scene scene = makeBuiltinScene();
  const Instance& body = findInstance(scene, "teapot body");
  ASSERT_TRUE(body.reflector);
  EXPECT_EQ(body.reflector->shape, ReflectorShape::Mesh);
  ASSERT_TRUE(body.reflector->center);
  const Material& mirror = scene.materials[body.material];
  EXPECT_FLOAT_EQ(mirror.metallic, 1.0f);
  EXPECT_FLOAT_EQ(mirror.roughness, 0.0f);
  EXPECT_NEAR(mirror.baseColorFactor.r, 0.95f, 1e-6f);
  for (const char* part : {"teapot handle", "teapot spout", "teapot knob"}) {
    const Instance& instance = findInstance(scene, part);
    EXPECT_FALSE(instance.reflector) << part;
    EXPECT_GT(scene.materials[instance.material].roughness, 0.0f) << part;
  }
  // The centre is a star centre of the body in world space.
  const Mesh& mesh = scene.meshes[body.mesh];
  const glm::dvec3 center(glm::inverse(body.transform) * glm::vec4(*body.reflector->center, 1.0f));
  std::mt19937 random(3);
  std::normal_distribution<double> gaussian;
  for (int ray = 0; ray < 50; ++ray) {
    const glm::dvec3 direction =
        glm::normalize(glm::dvec3(gaussian(random), gaussian(random), gaussian(random)));
    EXPECT_EQ(checks::rayHits(mesh, center, direction).size(), 1u);
  }
}

TEST(BuiltinScene, OneSphereTouchesTheTeapot) {
  const Scene scene = makeBuiltinScene();
  const Instance& body = findInstance(scene, "teapot body");
  const Instance& sphere = findInstance(scene, "touching sphere");
  const Mesh& sphereMesh = scene.meshes[sphere.mesh];
  const float radius = glm::length(sphereMesh.vertices[0].position);
  const glm::dvec3 center(sphere.transform[3]);
  const double distance = checks::distanceToMesh(scene.meshes[body.mesh], body.transform, center);
  EXPECT_NEAR(distance, radius, 1e-3);  // touching, not apart and not overlapping
  const glm::dvec3 contact(builtinSceneContactPoint());
  EXPECT_NEAR(checks::distanceToMesh(scene.meshes[body.mesh], body.transform, contact), 0.0, 1e-3);
  EXPECT_NEAR(glm::length(contact - center), radius, 1e-4);
  // The other objects near the teapot keep their distance.
  for (const char* name : {"red cube", "blue torus", "gold ball", "white pillar"}) {
    const Instance& other = findInstance(scene, name);
    // A sample of the other mesh's vertices keeps this fast.
    const std::vector<Vertex>& vertices = scene.meshes[other.mesh].vertices;
    double nearest = 1e300;
    for (size_t v = 0; v < vertices.size(); v += 1 + vertices.size() / 64) {
      const glm::dvec3 p(other.transform * glm::vec4(vertices[v].position, 1.0f));
      nearest = std::min(nearest, checks::distanceToMesh(scene.meshes[body.mesh], body.transform, p));
    }
    EXPECT_GT(nearest, 0.01) << name;
    EXPECT_LT(nearest, 0.5) << name;
  }
}

TEST(BuiltinScene, LightsAndCameras) {
  const Scene scene = makeBuiltinScene();
  bool point = false, directionalOrSpot = false;
  for (const Light& light : scene.lights) {
    if (light.type == LightType::Point) {
      point = true;
      EXPECT_LT(std::abs(light.position.x), 3.0f);  // inside the room
      EXPECT_LT(std::abs(light.position.z), 3.0f);
    } else {
      directionalOrSpot = true;
    }
    EXPECT_NEAR(glm::length(light.direction), 1.0f, 1e-5f);
  }
  EXPECT_TRUE(point);
  EXPECT_TRUE(directionalOrSpot);
  ASSERT_GE(scene.cameras.size(), 2u);
  EXPECT_EQ(scene.cameras[0].name, "default");
  // Every camera sees the teapot body's centre and the touching sphere inside the frame.
  const glm::vec3 teapot = *findInstance(scene, "teapot body").reflector->center;
  const glm::vec3 sphere(findInstance(scene, "touching sphere").transform[3]);
  for (const Camera& camera : scene.cameras) {
    for (glm::vec3 point3 : {teapot, sphere}) {
      glm::vec2 pixel;
      ASSERT_TRUE(projectToPixel(camera, 256, 256, point3, pixel)) << camera.name;
      EXPECT_GT(pixel.x, 16.0f) << camera.name;
      EXPECT_LT(pixel.x, 240.0f) << camera.name;
      EXPECT_GT(pixel.y, 16.0f) << camera.name;
      EXPECT_LT(pixel.y, 240.0f) << camera.name;
    }
  }
}

TEST(MirrorSphereScene, SphereReflectorAbovePlane) {
  const Scene scene = makeMirrorSphereScene(0.75f, {0.0f, 1.0f, 0.0f});
  const Instance& sphere = findInstance(scene, "mirror sphere");
  ASSERT_TRUE(sphere.reflector);
  EXPECT_EQ(sphere.reflector->shape, ReflectorShape::Sphere);
  ASSERT_TRUE(sphere.reflector->center);
  EXPECT_FLOAT_EQ(sphere.reflector->center->y, 1.0f);
  glm::vec3 lo, hi;
  instanceBounds(scene, uint32_t(&sphere - scene.instances.data()), lo, hi);
  EXPECT_NEAR(lo.y, 0.25f, 1e-5f);
  EXPECT_NEAR(hi.y, 1.75f, 1e-5f);
  EXPECT_EQ(computeStats(scene).reflectors, 1u);
  ASSERT_EQ(scene.cameras.size(), 1u);
  glm::vec2 pixel;
  ASSERT_TRUE(projectToPixel(scene.cameras[0], 64, 64, *sphere.reflector->center, pixel));
  EXPECT_NEAR(pixel.x, 32.0f, 0.5f);
  EXPECT_NEAR(pixel.y, 32.0f, 0.5f);
}

TEST(SceneStats, CountsAndBounds) {
  const Scene scene = makeMirrorSphereScene(1.0f, {0.0f, 1.5f, 0.0f});
  const SceneStats stats = computeStats(scene);
  EXPECT_EQ(stats.meshes, 3u);
  EXPECT_EQ(stats.instances, 3u);
  // plane 17 x 17, sphere 65 x 33, box 24 vertices
  EXPECT_EQ(stats.vertices, 17u * 17u + 65u * 33u + 24u);
  EXPECT_EQ(stats.triangles, 2u * 16u * 16u + 2u * 64u * 31u + 12u);
  EXPECT_EQ(stats.lights, 2u);
  EXPECT_EQ(stats.cameras, 1u);
  EXPECT_FLOAT_EQ(stats.boundsMin.x, -5.0f);
  EXPECT_FLOAT_EQ(stats.boundsMax.y, 2.5f);
}

// The mirror sphere of radius 1 at (0, 1.5, 0): its bounds, grown by half
// their largest side (2) on every side; none once no instance reflects.
TEST(SceneStats, ReflectorSurroundingsGrowTheReflectorsBounds) {
  Scene scene = makeMirrorSphereScene(1.0f, {0.0f, 1.5f, 0.0f});
  glm::vec3 lo, hi;
  ASSERT_TRUE(reflectorSurroundings(scene, 0.5f, lo, hi));
  EXPECT_NEAR(lo.x, -2.0f, 1e-3f);
  EXPECT_NEAR(lo.y, -0.5f, 1e-3f);
  EXPECT_NEAR(hi.y, 3.5f, 1e-3f);
  EXPECT_NEAR(hi.z, 2.0f, 1e-3f);
  for (Instance& instance : scene.instances) instance.reflector.reset();
  EXPECT_FALSE(reflectorSurroundings(scene, 0.5f, lo, hi));
}

}  // namespace
}  // namespace spec::scene

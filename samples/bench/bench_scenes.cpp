#include "samples/bench/bench_scenes.h"

#include <random>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "reflection/shape/sphere_shadow.h"

namespace spec::bench {
namespace {

constexpr float kMirrorRadius = 1.0f;
constexpr float kObjectRadius = 0.12f;
const glm::vec3 kEye(0.0f, 0.5f, 6.0f);

glm::vec3 randomDirection(std::mt19937& random) {
  std::normal_distribution<float> gaussian;
  return glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
}

bool inShadow(glm::vec3 q, float rho) {
  return reflection::ballHiddenFromSphere(glm::vec4(0.0f, 0.0f, 0.0f, kMirrorRadius), kEye, glm::vec4(q, rho));
}

glm::vec3 aroundPosition(std::mt19937& random) {
  std::uniform_real_distribution<float> radius(1.6f, 4.0f);
  return radius(random) * randomDirection(random);
}

glm::vec3 shadowPosition(std::mt19937& random) {
  // Behind the mirror, within a narrow cone about the line from the eye
  // through its centre, kept only where the test above proves it hidden.
  std::uniform_real_distribution<float> distance(1.8f, 4.0f), spread(-0.5f, 0.5f);
  const glm::vec3 back = -glm::normalize(kEye);
  for (;;) {
    const glm::vec3 side = glm::normalize(glm::cross(back, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(side, back);
    const float d = distance(random);
    const glm::vec3 q = d * back + d * 0.25f * (spread(random) * side + spread(random) * up);
    if (inShadow(q, kObjectRadius)) return q;
  }
}

glm::vec3 behindCameraPosition(std::mt19937& random) {
  // Behind the eye (z > 6.5) or far beside the view (|x| > 6 at the mirror's depth).
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f), behind(6.5f, 10.0f), beside(6.5f, 9.0f);
  if (unit(random) < 0.0f) return {3.0f * unit(random), 0.5f + 2.0f * unit(random), behind(random)};
  return {(unit(random) < 0.0f ? -1.0f : 1.0f) * beside(random), 0.5f + 2.0f * unit(random), 2.0f * unit(random)};
}

// Beyond the view's right edge, on the mirror's right (see OffScreenReflections).
glm::vec3 offScreenPosition(std::mt19937& random) {
  std::uniform_real_distribution<float> x(2.5f, 5.0f), y(-2.0f, 3.0f), z(-3.0f, 3.0f);
  return {x(random), y(random), z(random)};
}

glm::vec3 distantPosition(std::mt19937& random) {
  std::uniform_real_distribution<float> distance(45.0f, 90.0f);
  return distance(random) * randomDirection(random);
}

}  // namespace

const char* cloudLayoutName(CloudLayout layout) {
  switch (layout) {
    case CloudLayout::Around: return "around";
    case CloudLayout::ShadowCone: return "shadow cone";
    case CloudLayout::BehindCamera: return "behind camera";
    case CloudLayout::OffScreenReflections: return "off-screen reflections";
    case CloudLayout::Distant: return "distant";
  }
  return "unknown";
}

scene::Scene makeScalingScene(uint64_t vertices, CloudLayout layout) {
  scene::Scene scene;
  const uint32_t mirror = scene::addMaterial(scene, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  const uint32_t paint = scene::addMaterial(scene, "paint", {0.8f, 0.35f, 0.1f}, 0.0f, 0.6f);
  scene::Instance& sphere = scene::addInstance(
      scene, "mirror sphere", scene::addMesh(scene, scene::makeUvSphere(kMirrorRadius, 64, 32), "mirror"),
      mirror, glm::mat4(1.0f));
  sphere.reflector = scene::Reflector{scene::ReflectorShape::Sphere, glm::vec3(0.0f)};
  const uint32_t object = scene::addMesh(scene, scene::makeUvSphere(kObjectRadius, 31, 31), "object");
  const uint64_t perObject = scene.meshes[object].vertices.size();
  const uint64_t objects = std::max<uint64_t>(1, (vertices + perObject / 2) / perObject);
  std::mt19937 random(uint32_t(7 + vertices));
  for (uint64_t i = 0; i < objects; ++i) {
    const bool hidden = layout != CloudLayout::Around && i % 10 != 0;
    glm::vec3 at = aroundPosition(random);
    if (hidden && layout == CloudLayout::ShadowCone) at = shadowPosition(random);
    if (hidden && layout == CloudLayout::BehindCamera) at = behindCameraPosition(random);
    if (hidden && layout == CloudLayout::OffScreenReflections) at = offScreenPosition(random);
    if (hidden && layout == CloudLayout::Distant) at = distantPosition(random);
    scene::addInstance(scene, "object " + std::to_string(i), object, paint, scene::translation(at));
  }
  scene::addDirectionalLight(scene, "sun", {0.3f, -1.0f, -0.4f}, 2.0f);
  scene::Camera camera;
  camera.name = "bench";
  camera.eye = kEye;
  // 45 degrees of field: the view's half width at the mirror is 2.5, so
  // looking 2.1 to the left puts the mirror's right part beyond the edge.
  camera.target = layout == CloudLayout::OffScreenReflections ? glm::vec3(-2.1f, 0.3f, 0.0f) : glm::vec3(0.0f);
  camera.yfovDegrees = 45.0f;
  camera.znear = 0.1f;
  camera.zfar = layout == CloudLayout::Distant ? 100.0f : 30.0f;
  scene.cameras.push_back(camera);
  return scene;
}

}  // namespace spec::bench

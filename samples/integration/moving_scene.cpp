#include "samples/integration/moving_scene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"

namespace spec::integration {
namespace {

constexpr float kTwoPi = 6.28318530718f;

glm::vec3 mirrorCenter(float t) {
  return {0.5f * std::sin(kTwoPi * t), 1.1f + 0.15f * std::sin(2.0f * kTwoPi * t),
          0.3f * std::cos(kTwoPi * t)};
}

// An object circling the origin at `radius`, `phase` ahead, turning about its
// own vertical axis as it goes.
glm::mat4 orbit(float t, float phase, float radius, float height, float spin) {
  const float angle = kTwoPi * t + phase;
  const glm::vec3 position(radius * std::cos(angle), height, radius * std::sin(angle));
  return glm::rotate(scene::translation(position), spin * kTwoPi * t, glm::vec3(0, 1, 0));
}

}  // namespace

scene::Scene movingScene(uint32_t frame) {
  const float t = float(frame % kAnimationFrames) / float(kAnimationFrames);
  scene::Scene s;
  const uint32_t ground = scene::addMaterial(s, "ground", {0.6f, 0.6f, 0.55f}, 0.0f, 0.9f);
  const uint32_t mirror = scene::addMaterial(s, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  const uint32_t red = scene::addMaterial(s, "red", {0.8f, 0.1f, 0.1f}, 0.0f, 0.6f);
  const uint32_t green = scene::addMaterial(s, "green", {0.1f, 0.7f, 0.2f}, 0.0f, 0.5f);
  const uint32_t blue = scene::addMaterial(s, "blue", {0.15f, 0.25f, 0.9f}, 0.2f, 0.4f);

  scene::addMeshInstance(s, "ground", scene::makePlane(10.0f, 64), ground, glm::mat4(1.0f));
  // The mirror: an ellipsoid (a sphere mesh scaled unevenly) that drifts,
  // bobs, turns about the vertical and leans.
  const glm::vec3 center = mirrorCenter(t);
  const glm::mat4 mirrorTransform =
      glm::scale(glm::rotate(glm::rotate(scene::translation(center), 0.5f * kTwoPi * t,
                                         glm::vec3(0, 1, 0)),
                             0.3f, glm::vec3(1, 0, 0)),
                 kMirrorScale);
  scene::Instance& ellipsoid = scene::addMeshInstance(
      s, "mirror", scene::makeUvSphere(kMirrorRadius, 64, 32), mirror, mirrorTransform);
  ellipsoid.reflector = scene::Reflector{scene::ReflectorShape::Ellipsoid, center};
  // Finely tessellated: the method moves vertices, so what the mirror shows
  // must have vertices where its reflection bends.
  scene::addMeshInstance(s, "red box", scene::makeBox(glm::vec3(0.3f), 6), red,
                         orbit(t, 0.0f, 2.0f, 0.3f, 1.5f));
  scene::addMeshInstance(s, "green torus", scene::makeTorus(0.35f, 0.12f, 48, 16), green,
                         glm::rotate(orbit(t, kTwoPi / 3.0f, 2.1f,
                                           0.8f + 0.3f * std::sin(2.0f * kTwoPi * t), -1.0f),
                                     1.2f, glm::vec3(1, 0, 0)));
  // The ball leaves the scene for frames 20 to 39: the instance list changes
  // length from one frame to the next (its mesh stays registered).
  const uint32_t ball = scene::addMesh(s, scene::makeUvSphere(0.3f, 32, 16), "blue ball");
  const uint32_t f = frame % kAnimationFrames;
  if (f < 20 || f >= 40)
    scene::addInstance(s, "blue ball", ball, blue, orbit(t, 2.0f * kTwoPi / 3.0f, 1.9f, 0.3f, 0.5f));

  // Two directional lights, each shadowed by one layer of the host's shadow
  // map (host_shadows.h).
  scene::addDirectionalLight(s, "sun", {0.3f, -1.0f, -0.25f}, 2.5f);
  scene::addDirectionalLight(s, "sky", {-0.6f, -0.7f, 0.4f}, 1.0f).color = {0.6f, 0.7f, 1.0f};

  scene::Camera camera;
  camera.name = "host";
  camera.eye = {0.0f, 2.6f, 5.2f};
  camera.target = {0.0f, 1.0f, 0.0f};
  camera.yfovDegrees = 45.0f;
  s.cameras.push_back(camera);
  return s;
}

}  // namespace spec::integration

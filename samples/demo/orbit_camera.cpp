#include "samples/demo/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace spec::demo {
namespace {

constexpr float kMaxPitch = 1.4f;
constexpr float kMinDistance = 0.3f, kMaxDistance = 5.0f;

}  // namespace

OrbitCamera orbitFrom(const scene::Camera& camera) {
  OrbitCamera orbit;
  orbit.target = camera.target;
  const glm::vec3 offset = camera.eye - camera.target;
  orbit.distance = std::clamp(glm::length(offset), kMinDistance, kMaxDistance);
  orbit.yaw = std::atan2(offset.x, offset.z);
  orbit.pitch = std::clamp(std::asin(std::clamp(offset.y / std::max(glm::length(offset), 1e-6f), -1.0f, 1.0f)),
                           -kMaxPitch, kMaxPitch);
  return orbit;
}

OrbitCamera moved(OrbitCamera orbit, float yawStep, float pitchStep, float zoomFactor) {
  orbit.yaw += yawStep;
  orbit.pitch = std::clamp(orbit.pitch + pitchStep, -kMaxPitch, kMaxPitch);
  orbit.distance = std::clamp(orbit.distance * zoomFactor, kMinDistance, kMaxDistance);
  return orbit;
}

scene::Camera cameraOf(const OrbitCamera& orbit, const scene::Camera& lens) {
  scene::Camera camera = lens;
  const float c = std::cos(orbit.pitch);
  camera.eye = orbit.target + orbit.distance * glm::vec3(c * std::sin(orbit.yaw), std::sin(orbit.pitch),
                                                         c * std::cos(orbit.yaw));
  camera.target = orbit.target;
  camera.up = {0.0f, 1.0f, 0.0f};
  return camera;
}

}  // namespace spec::demo

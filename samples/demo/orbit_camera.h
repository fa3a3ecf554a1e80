#pragma once
// The window's movable camera: an orbit (yaw, pitch, distance) around a
// target, started from the demo path's camera of a frame. CPU only.
#include "engine/scene/scene.h"

namespace spec::demo {

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float yaw = 0.0f;       // radians about +Y, 0: the eye on +Z of the target
  float pitch = 0.3f;     // radians above the horizontal, within +-1.4
  float distance = 2.0f;  // metres, within 0.3 .. 5
};

// The orbit that puts the eye where `camera` has it, looking at its target.
OrbitCamera orbitFrom(const scene::Camera& camera);
// Turns and zooms, keeping pitch and distance in range.
OrbitCamera moved(OrbitCamera orbit, float yawStep, float pitchStep, float zoomFactor);
// The camera of `orbit` with the lens and planes of `lens`.
scene::Camera cameraOf(const OrbitCamera& orbit, const scene::Camera& lens);

}  // namespace spec::demo

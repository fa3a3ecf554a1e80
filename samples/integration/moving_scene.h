#pragma once
// The host's world over kAnimationFrames frames, as engine/scene data: a
// ground plane, a mirror ellipsoid (the reflector) that drifts, bobs and
// turns, and three objects circling it, each turning; the third leaves for
// frames 20 to 39. Everything is a function of the frame
// index alone, so the host draws frame f from movingScene(f) and a test rebuilds
// the very same frame for the Embree reference. Meshes, materials, lights and
// the camera are the same in every frame; instance transforms (and the
// reflector's centre) change, and so does the instance list. The lights are
// directional, the objects stay within kSceneRadius of (0, 1, 0) (for the
// host's shadow maps).
#include <cstdint>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::integration {

constexpr uint32_t kAnimationFrames = 60;

// The reflector: instance (and mesh) 1, a sphere mesh of kMirrorRadius around
// its object-space origin, scaled by kMirrorScale in its instance transform.
// Mesh 0, the ground, is the one open mesh.
constexpr uint32_t kReflectorInstance = 1;
constexpr float kMirrorRadius = 0.8f;
constexpr glm::vec3 kMirrorScale{1.0f, 0.8f, 0.9f};
constexpr uint32_t kGroundMesh = 0;
constexpr float kSceneRadius = 3.5f;

// Frame `frame` (taken modulo kAnimationFrames: the animation loops). The
// meshes are the same in every frame; the instance list is not.
scene::Scene movingScene(uint32_t frame);

}  // namespace spec::integration

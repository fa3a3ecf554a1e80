#pragma once
// The sample game scene: a closed room with textured floor and walls, a table,
// a shiny kettle on it (a smooth convex body of revolution with the teapot's
// knob, handle and spout: a mesh reflector), a chrome sphere on
// the table and a concave mirror on the wall (an open reflector, solved as the
// inside of its sphere clipped by its rim's plane), a
// character-like figure walking round the table, a ball rolling up to the
// kettle until it touches it, a cube circling on the table, a moving light and
// a camera that walks round the room.
//
// Deterministic: frame K's pose (every transform, the lights, the camera) is a
// pure function of K (poseDemoScene), so frame K rendered alone is frame K of
// any run. Only transforms, lights and the camera change between frames;
// meshes, materials and textures are built once (makeDemoScene).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "samples/host/reflector_setup.h"

namespace spec::demo {

// The demo's clock: frame K is at time K / kDemoFramesPerSecond seconds.
inline constexpr float kDemoFramesPerSecond = 30.0f;

// The animated instances, by index into Scene::instances.
struct DemoRig {
  uint32_t rollingBall = 0;
  uint32_t circlingCube = 0;
  std::vector<uint32_t> figure;  // the figure's parts, in kFigureParts order
  uint32_t kettleBody = 0;
  uint32_t chromeSphere = 0;
  uint32_t concaveMirror = 0;
  uint32_t movingLight = 0;  // index into Scene::lights
};

struct DemoScene {
  scene::Scene scene;  // cameras[0] is the demo camera
  DemoRig rig;
};

// The scene posed at frame 0.
DemoScene makeDemoScene();

// Poses `demo` at frame `frame`: the moving instances' transforms, the
// moving light and scene.cameras[0]. Everything else is left as it is.
void poseDemoScene(DemoScene& demo, uint32_t frame);

// The camera of frame `frame` (what poseDemoScene puts in cameras[0]).
scene::Camera demoCamera(uint32_t frame);

// How each reflector is solved: the kettle body by its cube map of r(d) around
// its centre, the chrome sphere in closed form, the concave mirror as the
// inside of its sphere clipped by its rim's plane. In findReflectors order.
std::vector<reflection::ReflectorSetup> demoReflectorSetups(const DemoScene& demo);

// Where the rolling ball touches the kettle body (world), and its period in
// frames (it touches at frames 0, P, 2P, ...); for tests.
glm::vec3 demoKettleContactPoint();
uint32_t demoBallPeriodFrames();

}  // namespace spec::demo

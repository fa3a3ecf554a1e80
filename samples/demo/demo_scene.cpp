#include "samples/demo/demo_scene.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/reflector_model.h"
#include "samples/demo/demo_meshes.h"

namespace spec::demo {
namespace {

using scene::addInstance;
using scene::addMaterial;
using scene::addMesh;
using scene::translation;

constexpr float kPi = 3.14159265f;
constexpr float kRoomHalf = 3.0f;
constexpr float kRoomHeight = 3.0f;
constexpr float kTableHeight = 0.775f;
// Newell units to metres: the kettle body's radius of 2 becomes 24 cm. The
// body is the demo's own, smooth and convex (makeKettleBody, and why there);
// knob, handle and spout are the teapot's.
constexpr float kKettleScale = 0.12f;
constexpr uint32_t kKettleTessellation = 16;
// The body is widest (radius 2, vertical tangent) at Newell height 0.9, a row
// of its vertices; a ball of that height's radius resting on the table touches
// it there, at the height of its own centre.
constexpr float kBallRadius = 0.9f * kKettleScale;
constexpr float kBodyRadius = 2.0f * kKettleScale;
// Periods in frames (at 30 frames per second).
constexpr float kBallPeriod = 120.0f;
constexpr float kCubePeriod = 180.0f;
constexpr float kFigurePeriod = 360.0f;
constexpr float kStridePeriod = 30.0f;
constexpr float kLightPeriod = 300.0f;
constexpr float kCameraPeriod = 720.0f;

const glm::vec3 kUp(0.0f, 1.0f, 0.0f);
// The concave mirror hangs on the left wall: a shallow cap of the sphere of
// radius kConcaveRadius around kConcaveCenter, its deepest point just in front
// of the wall, about 2 m across. The solver takes a concave mirror's eye and
// vertices inside its sphere (paper, section 4.4; a bowl on the table would have
// the eye outside its sphere); this sphere holds the whole room in front of the
// mirror, and the room lies within its focal length (6 m), so the mirror shows
// it upright and magnified, like a shaving mirror, with no caustic in view.
constexpr float kConcaveRadius = 12.0f;
constexpr float kConcaveHalfAngle = 0.085f;  // radians
const glm::vec3 kConcaveCenter(9.04f, 1.35f, 0.0f);

float phase(uint32_t frame, float period) { return 2.0f * kPi * float(frame) / period; }

uint32_t addTexturedMaterial(scene::Scene& scene, const std::string& name, scene::Texture texture,
                             float roughness) {
  scene.textures.push_back(std::move(texture));
  const uint32_t material = addMaterial(scene, name, glm::vec3(1.0f), 0.0f, roughness);
  scene.materials[material].baseColorTexture = int32_t(scene.textures.size() - 1);
  return material;
}

void addRoom(scene::Scene& scene) {
  const uint32_t plane = addMesh(scene, scene::makePlane(2.0f * kRoomHalf, 24), "room plane");
  const uint32_t floor = addTexturedMaterial(
      scene, "floor tiles", makeCheckerTexture("floor tiles", 256, 12, {200, 190, 170}, {90, 80, 70}), 0.8f);
  const uint32_t wallpaper = addTexturedMaterial(
      scene, "wallpaper", makeGrainTexture("wallpaper", 128, {120, 150, 190}, {60, 80, 120}), 0.9f);
  const uint32_t panels = addTexturedMaterial(
      scene, "wall panels", makeCheckerTexture("wall panels", 128, 6, {180, 90, 70}, {150, 70, 55}), 0.9f);
  const uint32_t ceiling = addMaterial(scene, "ceiling", {0.8f, 0.8f, 0.78f}, 0.0f, 0.9f);
  const glm::vec3 X(1, 0, 0), Z(0, 0, 1);
  const float quarter = glm::radians(90.0f);
  const float mid = 0.5f * kRoomHeight;
  // Walls are the floor plane turned up to face into the room.
  addInstance(scene, "floor", plane, floor, glm::mat4(1.0f));
  addInstance(scene, "ceiling", plane, ceiling, glm::rotate(translation({0, kRoomHeight, 0}), 2.0f * quarter, X));
  addInstance(scene, "back wall", plane, wallpaper, glm::rotate(translation({0, mid, -kRoomHalf}), quarter, X));
  addInstance(scene, "front wall", plane, wallpaper, glm::rotate(translation({0, mid, kRoomHalf}), -quarter, X));
  addInstance(scene, "left wall", plane, panels, glm::rotate(translation({-kRoomHalf, mid, 0}), -quarter, Z));
  addInstance(scene, "right wall", plane, panels, glm::rotate(translation({kRoomHalf, mid, 0}), quarter, Z));
}

void addFurniture(scene::Scene& scene) {
  const uint32_t wood = addTexturedMaterial(
      scene, "table wood", makeGrainTexture("table wood", 256, {170, 110, 60}, {105, 62, 30}), 0.6f);
  const float topThickness = 0.05f, legHalf = 0.03f;
  const uint32_t top = addMesh(scene, scene::makeBox({0.8f, 0.5f * topThickness, 0.5f}, 16), "table top");
  const float legHeight = kTableHeight - topThickness;
  const uint32_t leg = addMesh(scene, scene::makeBox({legHalf, 0.5f * legHeight, legHalf}, 2), "table leg");
  addInstance(scene, "table top", top, wood, translation({0, kTableHeight - 0.5f * topThickness, 0}));
  for (int i = 0; i < 4; ++i) {
    const float x = (i & 1) ? 0.72f : -0.72f, z = (i & 2) ? 0.42f : -0.42f;
    addInstance(scene, "table leg " + std::to_string(i), leg, wood, translation({x, 0.5f * legHeight, z}));
  }
  const uint32_t fabric = addMaterial(scene, "sofa fabric", {0.25f, 0.35f, 0.25f}, 0.0f, 0.95f);
  addInstance(scene, "sofa seat", addMesh(scene, scene::makeBox({0.9f, 0.22f, 0.4f}, 6), "sofa seat"), fabric,
              translation({0.0f, 0.22f, -2.45f}));
  addInstance(scene, "sofa back", addMesh(scene, scene::makeBox({0.9f, 0.4f, 0.12f}, 6), "sofa back"), fabric,
              translation({0.0f, 0.6f, -2.78f}));
  const uint32_t shelfWood = addMaterial(scene, "shelf", {0.55f, 0.4f, 0.25f}, 0.0f, 0.7f);
  addInstance(scene, "shelf", addMesh(scene, scene::makeBox({0.25f, 0.8f, 0.6f}, 6), "shelf"), shelfWood,
              translation({2.7f, 0.8f, 1.2f}));
}

void addReflectors(scene::Scene& scene, DemoRig& rig) {
  scene::Teapot kettle = scene::makeTeapot(kKettleTessellation);
  const glm::mat4 place = glm::scale(translation({0, kTableHeight, 0}), glm::vec3(kKettleScale));
  const uint32_t mirror = addMaterial(scene, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  const uint32_t steel = addMaterial(scene, "brushed steel", {0.75f, 0.75f, 0.78f}, 1.0f, 0.45f);
  const uint32_t ceramic = addMaterial(scene, "dark ceramic", {0.10f, 0.12f, 0.30f}, 0.0f, 0.5f);
  rig.kettleBody = uint32_t(scene.instances.size());
  scene::Instance& body =
      addInstance(scene, "kettle body",
                  addMesh(scene, makeKettleBody(4 * kKettleTessellation, kKettleTessellation), "kettle body"), mirror,
                  place);
  body.reflector = scene::Reflector{scene::ReflectorShape::Mesh,
                                    glm::vec3(place * glm::vec4(scene::teapotBodyCenter(), 1.0f))};
  addInstance(scene, "kettle knob", addMesh(scene, std::move(kettle.knob), "kettle knob"), ceramic, place);
  addInstance(scene, "kettle handle", addMesh(scene, std::move(kettle.handle), "kettle handle"), steel, place);
  addInstance(scene, "kettle spout", addMesh(scene, std::move(kettle.spout), "kettle spout"), steel, place);

  const glm::vec3 sphereCenter(-0.62f, kTableHeight + 0.1f, -0.36f);
  rig.chromeSphere = uint32_t(scene.instances.size());
  scene::Instance& sphere = addInstance(
      scene, "chrome sphere", addMesh(scene, scene::makeUvSphere(0.1f, 48, 24), "chrome sphere"), mirror,
      translation(sphereCenter));
  sphere.reflector = scene::Reflector{scene::ReflectorShape::Sphere, sphereCenter};

  // The cap's lowest point -Y turned to face -X, towards the left wall.
  const glm::mat4 toWall = glm::rotate(translation(kConcaveCenter), -0.5f * kPi, glm::vec3(0, 0, 1));
  rig.concaveMirror = uint32_t(scene.instances.size());
  scene::Instance& bowl = addInstance(
      scene, "concave mirror",
      addMesh(scene, makeSphericalCap(kConcaveRadius, kConcaveHalfAngle, 96, 32), "concave mirror"), mirror, toWall);
  bowl.reflector = scene::Reflector{scene::ReflectorShape::Mesh, kConcaveCenter};
}

// The figure: parts placed relative to its root (feet on the floor, facing
// +Z), each swinging about its joint.
struct FigurePart {
  const char* name;
  glm::vec3 halfExtents;  // a box, or a sphere of radius halfExtents.x when sphere
  bool sphere;
  glm::vec3 joint;   // where it hangs from, root space
  glm::vec3 offset;  // its centre relative to the joint
  float swing;       // stride swing amplitude, radians (sign: which phase)
};

const FigurePart kFigureParts[] = {
    {"figure left leg", {0.045f, 0.2f, 0.045f}, false, {-0.07f, 0.42f, 0}, {0, -0.2f, 0}, 0.45f},
    {"figure right leg", {0.045f, 0.2f, 0.045f}, false, {0.07f, 0.42f, 0}, {0, -0.2f, 0}, -0.45f},
    {"figure torso", {0.13f, 0.2f, 0.07f}, false, {0, 0.42f, 0}, {0, 0.2f, 0}, 0.0f},
    {"figure head", {0.09f, 0.09f, 0.09f}, true, {0, 0.84f, 0}, {0, 0.1f, 0}, 0.0f},
    {"figure left arm", {0.035f, 0.17f, 0.035f}, false, {-0.17f, 0.8f, 0}, {0, -0.17f, 0}, -0.5f},
    {"figure right arm", {0.035f, 0.17f, 0.035f}, false, {0.17f, 0.8f, 0}, {0, -0.17f, 0}, 0.5f},
};

void addMovers(scene::Scene& scene, DemoRig& rig) {
  const uint32_t yellow = addMaterial(scene, "yellow plastic", {0.90f, 0.75f, 0.15f}, 0.0f, 0.5f);
  const uint32_t red = addMaterial(scene, "red plastic", {0.80f, 0.10f, 0.08f}, 0.0f, 0.4f);
  rig.rollingBall = uint32_t(scene.instances.size());
  addInstance(scene, "rolling ball", addMesh(scene, scene::makeUvSphere(kBallRadius, 32, 16), "rolling ball"),
              yellow, glm::mat4(1.0f));
  rig.circlingCube = uint32_t(scene.instances.size());
  addInstance(scene, "circling cube", addMesh(scene, scene::makeBox(glm::vec3(0.045f), 4), "circling cube"), red,
              glm::mat4(1.0f));

  const uint32_t cloth = addMaterial(scene, "figure cloth", {0.2f, 0.3f, 0.75f}, 0.0f, 0.7f);
  const uint32_t skin = addMaterial(scene, "figure skin", {0.85f, 0.65f, 0.5f}, 0.0f, 0.6f);
  for (const FigurePart& part : kFigureParts) {
    scene::Mesh mesh = part.sphere ? scene::makeUvSphere(part.halfExtents.x, 24, 12)
                                   : scene::makeBox(part.halfExtents, 3);
    rig.figure.push_back(uint32_t(scene.instances.size()));
    addInstance(scene, part.name, addMesh(scene, std::move(mesh), part.name), part.sphere ? skin : cloth,
                glm::mat4(1.0f));
  }
}

glm::vec3 movingLightPosition(uint32_t frame) {
  const float a = phase(frame, kLightPeriod);
  return {1.1f * std::cos(a), 2.35f, 1.1f * std::sin(a)};
}

}  // namespace

glm::vec3 demoKettleContactPoint() { return {0.0f, kTableHeight + kBallRadius, kBodyRadius}; }

uint32_t demoBallPeriodFrames() { return uint32_t(kBallPeriod); }

scene::Camera demoCamera(uint32_t frame) {
  const float a = 0.6f + phase(frame, kCameraPeriod);
  const float radius = 1.65f + 0.2f * std::sin(2.0f * a);
  scene::Camera camera;
  camera.name = "demo";
  camera.eye = {radius * std::sin(a), 1.4f + 0.1f * std::sin(3.0f * a), radius * std::cos(a)};
  camera.target = {0.0f, kTableHeight + 0.12f, 0.0f};
  camera.up = kUp;
  camera.yfovDegrees = 42.0f;
  camera.znear = 0.05f;
  camera.zfar = 12.0f;
  return camera;
}

void poseDemoScene(DemoScene& demo, uint32_t frame) {
  scene::Scene& s = demo.scene;
  // The ball rolls in front of the kettle and, once a period, up to its widest
  // point on the +Z seam, touching it; it spins as it rolls.
  const float b = phase(frame, kBallPeriod);
  const glm::vec3 contact = demoKettleContactPoint();
  const glm::vec3 ball(0.25f * std::sin(b), contact.y, contact.z + kBallRadius + 0.05f * (1.0f - std::cos(b)));
  s.instances[demo.rig.rollingBall].transform = glm::rotate(translation(ball), 2.0f * b, glm::vec3(0, 0, 1));
  // The cube circles the kettle on an ellipse, turning as it goes.
  const float c = phase(frame, kCubePeriod);
  const glm::vec3 cube(0.62f * std::cos(c), kTableHeight + 0.045f, 0.33f * std::sin(c));
  s.instances[demo.rig.circlingCube].transform = glm::rotate(translation(cube), -3.0f * c, kUp);
  // The figure walks round the table, swinging its limbs.
  const float f = phase(frame, kFigurePeriod);
  const float stride = std::sin(phase(frame, kStridePeriod));
  const glm::vec3 feet(1.35f * std::cos(f), 0.0f, 1.35f * std::sin(f));
  // Walking counter-clockwise seen from above: its forward (+Z) along the tangent.
  const glm::mat4 root = glm::rotate(translation(feet), -f, kUp);
  for (size_t i = 0; i < demo.rig.figure.size(); ++i) {
    const FigurePart& part = kFigureParts[i];
    const glm::mat4 swing = glm::rotate(translation(part.joint), part.swing * stride, glm::vec3(1, 0, 0));
    s.instances[demo.rig.figure[i]].transform = root * swing * translation(part.offset);
  }
  s.lights[demo.rig.movingLight].position = movingLightPosition(frame);
  s.cameras.at(0) = demoCamera(frame);
}

DemoScene makeDemoScene() {
  DemoScene demo;
  scene::Scene& s = demo.scene;
  addRoom(s);
  addFurniture(s);
  addReflectors(s, demo.rig);
  addMovers(s, demo.rig);
  demo.rig.movingLight = uint32_t(s.lights.size());
  scene::addPointLight(s, "moving lamp", movingLightPosition(0), {1.0f, 0.93f, 0.8f}, 7.0f);
  scene::addPointLight(s, "corner lamp", {-2.2f, 2.2f, 2.0f}, {0.7f, 0.8f, 1.0f}, 5.0f);
  s.cameras.push_back(demoCamera(0));
  poseDemoScene(demo, 0);
  return demo;
}

std::vector<reflection::ReflectorSetup> demoReflectorSetups(const DemoScene& demo) {
  std::vector<reflection::ReflectorSetup> setups;
  for (const reflection::ReflectorSurface& surface : reflection::findReflectors(demo.scene)) {
    reflection::ReflectorModel model;
    if (surface.instance == demo.rig.concaveMirror) {
      reflection::Ellipsoid sphere;
      sphere.center = kConcaveCenter;
      sphere.radii = glm::vec3(kConcaveRadius);
      model = reflection::analyticReflector(sphere, kConcaveCenter, reflection::MirrorSide::Inside);
    } else if (surface.shape == scene::ReflectorShape::Mesh) {
      // The module builds the cube map of r(d) on the GPU; only its size is read here.
      model.evaluation = reflection::ReflectorEvaluation::CubeMap;
      model.origin = surface.center;
    } else {
      model = reflection::analyticReflector(surface.ellipsoid, surface.center);
    }
    setups.push_back(reflection::reflectorSetup(demo.scene, surface, std::move(model)));
  }
  return setups;
}

}  // namespace spec::demo

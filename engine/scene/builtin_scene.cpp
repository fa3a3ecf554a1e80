#include "engine/scene/builtin_scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"

namespace spec::scene {

namespace {

// Newell units to metres: the body's radius of 2 becomes 24 cm.
constexpr float kTeapotScale = 0.12f;
constexpr float kTableHeight = 0.775f;  // top surface of the table
constexpr uint32_t kTeapotTessellation = 24;

// The body is widest (radius 2, vertical tangent) at height 0.9 on its
// quadrant seams, where a patch corner puts a vertex exactly on the surface.
// A sphere of that radius standing on the table at that seam touches the body
// there, at the height of its own centre.
constexpr float kContactHeight = 0.9f * kTeapotScale;
constexpr float kBodyRadius = 2.0f * kTeapotScale;

Camera camera(const std::string& name, glm::vec3 eye, glm::vec3 target, float yfov) {
  Camera c;
  c.name = name;
  c.eye = eye;
  c.target = target;
  c.yfovDegrees = yfov;
  c.znear = 0.05f;
  c.zfar = 30.0f;
  return c;
}

void addRoom(Scene& scene) {
  const uint32_t plane = addMesh(scene, makePlane(6.0f, 32), "room plane");
  const uint32_t floor = addMaterial(scene, "floor", {0.60f, 0.55f, 0.45f}, 0.0f, 0.9f);
  const uint32_t back = addMaterial(scene, "back wall", {0.45f, 0.55f, 0.70f}, 0.0f, 0.9f);
  const uint32_t left = addMaterial(scene, "left wall", {0.70f, 0.35f, 0.30f}, 0.0f, 0.9f);
  const uint32_t right = addMaterial(scene, "right wall", {0.35f, 0.60f, 0.35f}, 0.0f, 0.9f);
  const glm::vec3 X(1, 0, 0), Z(0, 0, 1);
  const float quarter = glm::radians(90.0f);
  // Walls are the floor plane turned up: +Y onto +Z, +X or -X; open at the front and top.
  addInstance(scene, "floor", plane, floor, glm::mat4(1.0f));
  addInstance(scene, "back wall", plane, back,
              glm::rotate(translation({0, 3, -3}), quarter, X));
  addInstance(scene, "left wall", plane, left,
              glm::rotate(translation({-3, 3, 0}), -quarter, Z));
  addInstance(scene, "right wall", plane, right,
              glm::rotate(translation({3, 3, 0}), quarter, Z));
}

void addTable(Scene& scene) {
  const uint32_t wood = addMaterial(scene, "wood", {0.45f, 0.28f, 0.15f}, 0.0f, 0.7f);
  const float topThickness = 0.05f, legHalf = 0.03f;
  const uint32_t top = addMesh(scene, makeBox({0.8f, 0.5f * topThickness, 0.5f}, 32), "table top");
  const float legHeight = kTableHeight - topThickness;
  const uint32_t leg = addMesh(scene, makeBox({legHalf, 0.5f * legHeight, legHalf}), "table leg");
  addInstance(scene, "table top", top, wood, translation({0, kTableHeight - 0.5f * topThickness, 0}));
  for (int i = 0; i < 4; ++i) {
    const float x = (i & 1) ? 0.72f : -0.72f, z = (i & 2) ? 0.42f : -0.42f;
    addInstance(scene, "table leg " + std::to_string(i), leg, wood,
                translation({x, 0.5f * legHeight, z}));
  }
}

void addTeapot(Scene& scene) {
  Teapot teapot = makeTeapot(kTeapotTessellation);
  const glm::mat4 place =
      glm::scale(translation({0, kTableHeight, 0}), glm::vec3(kTeapotScale));
  const uint32_t mirror = addMaterial(scene, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  const uint32_t steel = addMaterial(scene, "brushed steel", {0.75f, 0.75f, 0.78f}, 1.0f, 0.45f);
  const uint32_t ceramic = addMaterial(scene, "dark ceramic", {0.10f, 0.12f, 0.30f}, 0.0f, 0.5f);
  Instance& body = addInstance(scene, "teapot body", addMesh(scene, std::move(teapot.body), "teapot body"),
                               mirror, place);
  body.reflector = Reflector{ReflectorShape::Mesh, glm::vec3(place * glm::vec4(teapotBodyCenter(), 1))};
  addInstance(scene, "teapot knob", addMesh(scene, std::move(teapot.knob), "teapot knob"), ceramic, place);
  addInstance(scene, "teapot handle", addMesh(scene, std::move(teapot.handle), "teapot handle"), steel,
              place);
  addInstance(scene, "teapot spout", addMesh(scene, std::move(teapot.spout), "teapot spout"), steel,
              place);
}

void addNeighbours(Scene& scene) {
  const uint32_t red = addMaterial(scene, "red plastic", {0.80f, 0.10f, 0.08f}, 0.0f, 0.4f);
  const uint32_t yellow = addMaterial(scene, "yellow", {0.90f, 0.75f, 0.15f}, 0.0f, 0.6f);
  const uint32_t blue = addMaterial(scene, "blue", {0.15f, 0.30f, 0.85f}, 0.0f, 0.5f);
  const uint32_t gold = addMaterial(scene, "rough gold", {1.00f, 0.78f, 0.34f}, 1.0f, 0.35f);
  const uint32_t white = addMaterial(scene, "white", {0.85f, 0.85f, 0.85f}, 0.0f, 0.8f);

  // On the table, around the teapot.
  const float touchingRadius = kContactHeight;
  const uint32_t smallSphere = addMesh(scene, makeUvSphere(touchingRadius, 48, 24), "small sphere");
  addInstance(scene, "touching sphere", smallSphere, yellow,
              translation(builtinSceneContactPoint() + glm::vec3(0, 0, touchingRadius)));
  const uint32_t cube = addMesh(scene, makeBox(glm::vec3(0.07f)), "cube");
  addInstance(scene, "red cube", cube, red,
              glm::rotate(translation({-0.18f, kTableHeight + 0.07f, -0.36f}), 0.5f, glm::vec3(0, 1, 0)));
  const uint32_t torus = addMesh(scene, makeTorus(0.09f, 0.03f, 64, 32), "torus");
  addInstance(scene, "blue torus", torus, blue,
              translation({-0.42f, kTableHeight + 0.03f, 0.22f}));
  const uint32_t ball = addMesh(scene, makeUvSphere(0.1f, 64, 32), "ball");
  addInstance(scene, "gold ball", ball, gold, translation({0.55f, kTableHeight + 0.1f, -0.15f}));
  const uint32_t tallBox = addMesh(scene, makeBox({0.05f, 0.15f, 0.05f}, 8), "tall box");
  addInstance(scene, "white pillar", tallBox, white, translation({0.30f, kTableHeight + 0.15f, -0.38f}));

  // On the floor.
  const uint32_t crate = addMesh(scene, makeBox({0.3f, 0.3f, 0.3f}, 8), "crate");
  addInstance(scene, "crate", crate, red,
              glm::rotate(translation({-1.8f, 0.3f, -1.6f}), 0.3f, glm::vec3(0, 1, 0)));
  const uint32_t bigSphere = addMesh(scene, makeUvSphere(0.4f, 64, 32), "big sphere");
  addInstance(scene, "big sphere", bigSphere, white, translation({1.7f, 0.4f, -1.5f}));
}

}  // namespace

glm::vec3 builtinSceneContactPoint() {
  // The +Z seam of the body (Newell's -Y) at its widest.
  return {0.0f, kTableHeight + kContactHeight, kBodyRadius};
}

Scene makeBuiltinScene() {
  Scene scene;
  addRoom(scene);
  addTable(scene);
  addTeapot(scene);
  addNeighbours(scene);

  addPointLight(scene, "ceiling bulb", {0.9f, 2.4f, 1.2f}, {1.0f, 0.95f, 0.85f}, 6.0f);
  Light spot;
  spot.name = "spot on the teapot";
  spot.type = LightType::Spot;
  spot.position = {-1.2f, 2.3f, 1.4f};
  spot.direction = glm::normalize(glm::vec3(0, kTableHeight + 0.2f, 0) - spot.position);
  spot.color = {0.9f, 0.95f, 1.0f};
  spot.intensity = 25.0f;
  spot.innerConeAngle = 0.25f;
  spot.outerConeAngle = 0.4f;
  scene.lights.push_back(spot);
  addDirectionalLight(scene, "sun", {-0.35f, -1.0f, -0.25f}, 1.5f).color = {1.0f, 0.97f, 0.9f};

  const glm::vec3 teapot(0.0f, kTableHeight + 0.16f, 0.0f);
  // From the front right, so the touching sphere (on +Z) stands left of the body.
  scene.cameras.push_back(camera("default", {1.25f, 1.35f, 1.05f}, teapot, 40.0f));
  scene.cameras.push_back(camera("overview", {2.4f, 2.3f, 2.8f}, {0, 0.7f, 0}, 50.0f));
  scene.cameras.push_back(camera("closeup", {0.5f, 1.05f, 0.95f}, teapot + glm::vec3(0, -0.05f, 0.1f), 35.0f));
  return scene;
}

Scene makeMirrorSphereScene(float radius, glm::vec3 center) {
  Scene scene;
  const uint32_t ground = addMaterial(scene, "ground", {0.6f, 0.6f, 0.6f}, 0.0f, 0.9f);
  const uint32_t mirror = addMaterial(scene, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  const uint32_t red = addMaterial(scene, "red", {0.8f, 0.1f, 0.1f}, 0.0f, 0.6f);
  addInstance(scene, "ground", addMesh(scene, makePlane(10.0f, 16), "ground"), ground, glm::mat4(1.0f));
  Instance& sphere = addInstance(scene, "mirror sphere", addMesh(scene, makeUvSphere(radius, 64, 32), "sphere"),
                                 mirror, translation(center));
  sphere.reflector = Reflector{ReflectorShape::Sphere, center};
  addInstance(scene, "red box", addMesh(scene, makeBox(glm::vec3(0.4f)), "box"), red,
              translation({center.x + radius + 1.0f, 0.4f, center.z - 0.5f}));
  addPointLight(scene, "lamp", center + glm::vec3(2, 3, 2), glm::vec3(1.0f), 20.0f);
  addDirectionalLight(scene, "sun", {0.3f, -1.0f, -0.2f}, 1.0f);
  scene.cameras.push_back(camera("default", center + glm::vec3(0, 1, 3.0f + 2.0f * radius), center, 45.0f));
  return scene;
}

}  // namespace spec::scene

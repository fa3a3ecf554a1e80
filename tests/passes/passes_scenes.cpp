#include "tests/passes/passes_scenes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"

namespace spec::passes_test {

namespace {

using scene::Instance;
using scene::Material;
using scene::Mesh;
using scene::Scene;

using scene::addMaterial;
using scene::addMeshInstance;

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

// Floor, a point light and a directional light, as in makeMirrorSphereScene.
// The floor is finely tessellated (12.5 cm quads): the method interpolates
// linearly between reflected vertices (paper 4.5), so a coarse floor would
// measure its tessellation rather than the method.
Scene baseScene() {
  Scene s;
  addMeshInstance(s, "floor", scene::makePlane(12.0f, 96), addMaterial(s, glm::vec3(0.6f), 0.0f, 0.9f),
      glm::mat4(1.0f));
  scene::Light lamp;
  lamp.name = "lamp";
  lamp.position = {2.0f, 4.5f, 2.0f};
  lamp.intensity = 20.0f;
  s.lights.push_back(lamp);
  scene::addDirectionalLight(s, "sun", {0.3f, -1.0f, -0.2f}, 1.0f);
  return s;
}

uint32_t mirrorMaterial(Scene& s) { return addMaterial(s, glm::vec3(0.95f), 1.0f, 0.0f); }

scene::Camera lookAt(glm::vec3 eye, glm::vec3 target, float fov = 40.0f) {
  scene::Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.yfovDegrees = fov;
  camera.znear = 0.05f;
  camera.zfar = 50.0f;
  return camera;
}

void useDefaultSetups(TestScene& t) { t.reflectors = reflection::defaultReflectorSetups(t.scene); }

// The lower half (y <= 0) of a UV sphere, wound so its inner side is the front.
Mesh makeBowl(float radius, uint32_t segments, uint32_t rings) {
  Mesh sphere = scene::makeUvSphere(radius, segments, rings);
  Mesh bowl;
  std::vector<int32_t> remap(sphere.vertices.size(), -1);
  for (size_t t = 0; t + 2 < sphere.indices.size(); t += 3) {
    const uint32_t a = sphere.indices[t], b = sphere.indices[t + 1], c = sphere.indices[t + 2];
    const float top = std::max({sphere.vertices[a].position.y, sphere.vertices[b].position.y,
                                sphere.vertices[c].position.y});
    if (top > 1.0e-4f * radius) continue;
    for (uint32_t v : {a, c, b}) {  // reversed: the inside faces front
      if (remap[v] < 0) {
        remap[v] = int32_t(bowl.vertices.size());
        scene::Vertex vertex = sphere.vertices[v];
        vertex.normal = -vertex.normal;
        bowl.vertices.push_back(vertex);
      }
      bowl.indices.push_back(uint32_t(remap[v]));
    }
  }
  return bowl;
}

// A sphere of radius `radius` with a smooth horn towards unit direction `tip`:
// r(d) = radius (1 + height exp(-(1 - d.tip) / width)), star-shaped around its
// centre (r > 0) and not convex, so the horn hides part of the sphere behind it.
struct HornedSphere {
  float radius = 1.0f;
  float height = 0.5f;
  float width = 0.03f;  // 1 - cos of the horn's angular radius, about
  glm::vec3 tip{0.0f, 1.0f, 0.0f};

  float bump(glm::vec3 d) const { return height * std::exp(-(1.0f - glm::dot(d, tip)) / width); }
  glm::vec3 point(glm::vec3 d) const { return radius * (1.0f + bump(d)) * d; }
  // The surface F(x) = |x| - r(x / |x|) = 0 has the normal d - grad_s r / r,
  // grad_s r = radius bump(d) (tip - (d.tip) d) / width, the gradient of r on
  // the unit sphere.
  glm::vec3 normal(glm::vec3 d) const {
    const float r = radius * (1.0f + bump(d));
    const glm::vec3 gradient = radius * bump(d) * (tip - glm::dot(d, tip) * d) / width;
    return glm::normalize(d - gradient / r);
  }
  // A unit UV sphere's vertices moved along their directions.
  Mesh mesh(uint32_t segments, uint32_t rings) const {
    Mesh m = scene::makeUvSphere(1.0f, segments, rings);
    for (scene::Vertex& v : m.vertices) {
      const glm::vec3 d = glm::normalize(v.position);
      v.position = point(d);
      v.normal = normal(d);
    }
    return m;
  }
};

// A regular icosahedron with circumradius `radius`, flat shaded (a vertex
// per face corner, the face's normal).
Mesh makeIcosahedron(float radius) {
  const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
  const glm::vec3 corners[12] = {{-1, g, 0}, {1, g, 0},  {-1, -g, 0}, {1, -g, 0},
                                 {0, -1, g}, {0, 1, g},  {0, -1, -g}, {0, 1, -g},
                                 {g, 0, -1}, {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  const uint32_t faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Mesh mesh;
  mesh.name = "icosahedron";
  for (const auto& face : faces) {
    const glm::vec3 a = radius * glm::normalize(corners[face[0]]);
    const glm::vec3 b = radius * glm::normalize(corners[face[1]]);
    const glm::vec3 c = radius * glm::normalize(corners[face[2]]);
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, c - a));
    for (const glm::vec3& p : {a, b, c}) {
      mesh.indices.push_back(uint32_t(mesh.vertices.size()));
      mesh.vertices.push_back({p, normal, glm::vec2(0.0f)});
    }
  }
  return mesh;
}

}  // namespace

TestScene coarseContactScene() {
  TestScene t{"coarse_contact", baseScene(), {}, {}};
  Scene& s = t.scene;
  const glm::vec3 center(0.0f, 1.5f, 0.0f);
  Instance& mirror = addMeshInstance(s, "mirror sphere", scene::makeUvSphere(1.0f, 96, 48),
                                     mirrorMaterial(s), at(center));
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Sphere, center};
  // Each pushed 5 cm into the sphere along the direction to its centre.
  const glm::vec3 boxDirection = glm::normalize(glm::vec3(-0.75f, -0.1f, 0.65f));
  const float boxHalf = 0.35f;
  addMeshInstance(s, "coarse box", scene::makeBox(glm::vec3(boxHalf)),
                  addMaterial(s, {0.85f, 0.15f, 0.1f}, 0.0f, 0.6f),
                  at(center + boxDirection * (1.0f + boxHalf - 0.05f)));
  const glm::vec3 icoDirection = glm::normalize(glm::vec3(0.7f, -0.2f, 0.7f));
  const float icoRadius = 0.4f;
  addMeshInstance(s, "coarse icosahedron", makeIcosahedron(icoRadius),
                  addMaterial(s, {0.15f, 0.7f, 0.2f}, 0.0f, 0.6f),
                  at(center + icoDirection * (1.0f + icoRadius * 0.8f)));
  t.camera = lookAt(center + glm::vec3(0.0f, 0.8f, 4.4f), center);
  useDefaultSetups(t);
  return t;
}

TestScene contactScene() {
  TestScene t{"contact", baseScene(), {}, {}};
  Scene& s = t.scene;
  const glm::vec3 center(0.0f, 1.5f, 0.0f);
  Instance& mirror = addMeshInstance(s, "mirror sphere", scene::makeUvSphere(1.0f, 96, 48), mirrorMaterial(s),
                         at(center));
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Sphere, center};
  const glm::vec3 touching = glm::normalize(glm::vec3(0.65f, -0.25f, 0.7f));
  const float small = 0.35f;
  addMeshInstance(s, "touching sphere", scene::makeUvSphere(small, 48, 24),
      addMaterial(s, {0.1f, 0.3f, 0.85f}, 0.0f, 0.5f), at(center + touching * (1.0f + small)));
  addMeshInstance(s, "red box", scene::makeBox(glm::vec3(0.4f)), addMaterial(s, {0.8f, 0.1f, 0.1f}, 0.0f, 0.6f),
      at({-1.6f, 0.4f, 0.6f}));
  t.camera = lookAt(center + glm::vec3(0.4f, 1.0f, 4.2f), center);
  useDefaultSetups(t);
  return t;
}

TestScene closeObjectsScene() {
  TestScene t{"close_objects", baseScene(), {}, {}};
  Scene& s = t.scene;
  const glm::vec3 radii(1.25f, 0.9f, 1.25f);
  const glm::vec3 center(0.0f, radii.y, 0.0f);  // resting on the floor
  Instance& kettle = addMeshInstance(s, "kettle body", scene::makeUvSphere(1.0f, 96, 48), mirrorMaterial(s),
                         glm::scale(at(center), radii));
  kettle.reflector = scene::Reflector{scene::ReflectorShape::Ellipsoid, center};
  // Neighbours 3-8 cm from the surface along their direction from the centre.
  const auto near = [&](glm::vec3 direction, float gap) {
    const glm::vec3 d = glm::normalize(direction);
    const float r = 1.0f / std::sqrt(glm::dot(d / radii, d / radii));  // ellipsoid radius along d
    return center + d * (r + gap);
  };
  addMeshInstance(s, "box", scene::makeBox(glm::vec3(0.22f)), addMaterial(s, {0.85f, 0.15f, 0.1f}, 0.0f, 0.6f),
      at(near({1.0f, -0.2f, 0.5f}, 0.05f + 0.22f * 1.2f)));
  addMeshInstance(s, "ball", scene::makeUvSphere(0.25f, 48, 24), addMaterial(s, {0.1f, 0.7f, 0.2f}, 0.0f, 0.4f),
      at(near({-0.8f, 0.1f, 0.9f}, 0.03f + 0.25f)));
  addMeshInstance(s, "ring", scene::makeTorus(0.28f, 0.08f, 48, 16),
      addMaterial(s, {0.9f, 0.75f, 0.1f}, 0.0f, 0.5f),
      glm::rotate(at(near({0.1f, 1.0f, 0.35f}, 0.09f)), 0.3f, glm::vec3(1, 0, 0)));
  t.camera = lookAt({0.6f, 2.3f, 4.6f}, center + glm::vec3(0.0f, 0.1f, 0.0f));
  useDefaultSetups(t);
  return t;
}

TestScene teapotScene() {
  TestScene t{"teapot", baseScene(), {}, {}};
  Scene& s = t.scene;
  const float scale = 0.4f;  // Newell's units: body radius 2, height 3.15 -> 0.8 m, 1.26 m
  const glm::mat4 place = glm::scale(glm::mat4(1.0f), glm::vec3(scale));
  scene::Teapot teapot = scene::makeTeapot(12);
  Instance& body = addMeshInstance(s, "teapot body", std::move(teapot.body), mirrorMaterial(s), place);
  body.reflector = scene::Reflector{scene::ReflectorShape::Mesh,
                                    glm::vec3(place * glm::vec4(scene::teapotBodyCenter(), 1.0f))};
  const uint32_t rough = addMaterial(s, glm::vec3(0.3f), 0.0f, 0.5f);
  addMeshInstance(s, "teapot spout", std::move(teapot.spout), rough, place);
  addMeshInstance(s, "teapot handle", std::move(teapot.handle), rough, place);
  addMeshInstance(s, "teapot knob", std::move(teapot.knob), rough, place);
  // A ball resting on the floor against the body's widest part (radius 0.8 m
  // at about 0.5 m height), and a box a few centimetres from it.
  const float ball = 0.22f;
  addMeshInstance(s, "ball", scene::makeUvSphere(ball, 48, 24), addMaterial(s, {0.1f, 0.7f, 0.2f}, 0.0f, 0.4f),
      at({-0.25f, ball, 0.8f + ball - 0.02f}));
  addMeshInstance(s, "box", scene::makeBox(glm::vec3(0.18f)), addMaterial(s, {0.85f, 0.15f, 0.1f}, 0.0f, 0.6f),
      at({0.55f, 0.18f, 0.85f}));
  t.camera = lookAt({0.3f, 1.6f, 3.6f}, {0.0f, 0.5f, 0.0f});
  t.reflectors = reflection::defaultReflectorSetups(t.scene, 256);
  return t;
}

TestScene hiddenBackScene() {
  TestScene t{"hidden_back", baseScene(), {}, {}};
  Scene& s = t.scene;
  const glm::vec3 center(0.0f, 1.2f, 0.0f);
  Instance& mirror = addMeshInstance(s, "mirror sphere", scene::makeUvSphere(1.0f, 96, 48), mirrorMaterial(s),
                         at(center));
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Sphere, center};
  const glm::vec3 boxCenter = center + glm::vec3(0.75f, -0.55f, 1.5f);
  const glm::vec3 half(0.3f, 0.3f, 0.2f);
  addMeshInstance(s, "green box", scene::makeBox(half), addMaterial(s, {0.1f, 0.7f, 0.2f}, 0.0f, 0.6f),
      at(boxCenter));
  // A thin red plate on the box's face towards the mirror (-Z).
  addMeshInstance(s, "red back", scene::makeBox({half.x, half.y, 0.02f}),
      addMaterial(s, {0.9f, 0.05f, 0.05f}, 0.0f, 0.6f),
      at(boxCenter - glm::vec3(0.0f, 0.0f, half.z + 0.02f)));
  t.camera = lookAt(center + glm::vec3(-0.4f, 2.2f, 4.6f), center + glm::vec3(0.3f, -0.2f, 0.4f));
  useDefaultSetups(t);
  return t;
}

TestScene bowlScene() {
  TestScene t{"bowl", baseScene(), {}, {}};
  Scene& s = t.scene;
  const float radius = 1.5f;
  const glm::vec3 center(0.0f, radius, 0.0f);  // the bowl's bottom rests on the floor
  Instance& bowl = addMeshInstance(s, "bowl", makeBowl(radius, 128, 64), mirrorMaterial(s), at(center));
  bowl.reflector = scene::Reflector{scene::ReflectorShape::Mesh, center};
  addMeshInstance(s, "near ball", scene::makeUvSphere(0.2f, 48, 24),
      addMaterial(s, {0.1f, 0.3f, 0.9f}, 0.0f, 0.5f), at({0.35f, 0.38f, -0.1f}));
  addMeshInstance(s, "far box", scene::makeBox(glm::vec3(0.22f)),
      addMaterial(s, {0.9f, 0.5f, 0.1f}, 0.0f, 0.6f), at({0.0f, 2.15f, -0.8f}));
  t.camera = lookAt({0.0f, 2.55f, 0.95f}, {0.0f, 0.5f, -0.2f}, 60.0f);
  const reflection::ReflectorSurface surface = reflection::findReflectors(s).at(0);
  reflection::Ellipsoid sphere;
  sphere.center = center;
  sphere.radii = glm::vec3(radius);
  t.reflectors = {reflection::reflectorSetup(
      s, surface,
      reflection::analyticReflector(sphere, center, reflection::MirrorSide::Inside))};
  return t;
}

TestScene occludedMirrorScene() {
  TestScene t = contactScene();
  t.name = "occluded_mirror";
  // Halfway between the eye and the mirror's centre, a little to the left.
  addMeshInstance(t.scene, "pillar", scene::makeBox({0.1f, 1.2f, 0.1f}),
      addMaterial(t.scene, {0.2f, 0.25f, 0.8f}, 0.0f, 0.6f), at({-0.25f, 1.2f, 2.1f}));
  return t;
}

TestScene selfOccludingScene() {
  TestScene t{"self_occluding", baseScene(), {}, {}};
  Scene& s = t.scene;
  const glm::vec3 center(0.0f, 1.2f, 0.0f);
  t.camera = lookAt(center + glm::vec3(0.6f, 0.4f, 3.9f), center, 35.0f);
  // Directions from the centre, by their angle above the eye's direction in
  // the plane of the eye and the vertical: the horn at 35 degrees hides the
  // sphere from about 63 to 78 degrees, which still faces the eye (the
  // sphere's horizon seen from 4 m lies at 78 degrees).
  const glm::vec3 towardsEye = glm::normalize(t.camera.eye - center);
  const glm::vec3 up = glm::normalize(glm::vec3(0, 1, 0) - towardsEye.y * towardsEye);
  const auto above = [&](float degrees) {
    return std::cos(glm::radians(degrees)) * towardsEye + std::sin(glm::radians(degrees)) * up;
  };
  HornedSphere shape;
  shape.radius = 0.8f;
  shape.height = 0.6f;
  shape.tip = above(35.0f);
  Instance& mirror = addMeshInstance(s, "horned mirror", shape.mesh(160, 80), mirrorMaterial(s),
                                     at(center));
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Mesh, center};
  addMeshInstance(s, "box", scene::makeBox(glm::vec3(0.25f), 4),
      addMaterial(s, {0.85f, 0.15f, 0.1f}, 0.0f, 0.6f), at({1.3f, 0.25f, 0.9f}));
  // The last instance: a decal 2 mm above the hidden part (64 to 77 degrees,
  // 30 degrees to either side), following the surface. Its reflection lies
  // right under it: a reflection point moves away from V's foot by about the
  // height times the tangent of the angle of incidence, a centimetre here
  // (an object a few centimetres off the hidden part is seen, at these
  // grazing angles, on the horn's own back).
  Mesh decal = scene::makePlane(1.0f, 16);
  const glm::vec3 side = glm::normalize(glm::cross(up, towardsEye));
  for (scene::Vertex& v : decal.vertices) {
    const float a = glm::radians(70.5f + 13.0f * v.position.z);
    const float b = glm::radians(30.0f * v.position.x);
    const glm::vec3 d = std::cos(b) * (std::cos(a) * towardsEye + std::sin(a) * up) + std::sin(b) * side;
    v.normal = shape.normal(d);
    v.position = shape.point(d) + 0.002f * v.normal;
  }
  // Glowing: what the mirror reflects of it is its side towards the mirror,
  // which no light reaches.
  const uint32_t glow = addMaterial(s, {0.95f, 0.75f, 0.1f}, 0.0f, 0.5f);
  s.materials[glow].emissive = glm::vec3(2.0f, 1.5f, 0.2f);
  addMeshInstance(s, "hidden decal", std::move(decal), glow, at(center));
  useDefaultSetups(t);
  return t;
}

TestScene twoMirrorsScene() {
  TestScene t{"two_mirrors", baseScene(), {}, {}};
  Scene& s = t.scene;
  const uint32_t mirror = mirrorMaterial(s);
  for (float x : {-1.15f, 1.15f}) {
    const glm::vec3 center(x, 1.0f, 0.0f);
    Instance& sphere = addMeshInstance(s, x < 0.0f ? "left mirror" : "right mirror",
                           scene::makeUvSphere(0.9f, 96, 48), mirror, at(center));
    sphere.reflector = scene::Reflector{scene::ReflectorShape::Sphere, center};
  }
  addMeshInstance(s, "box", scene::makeBox(glm::vec3(0.25f)), addMaterial(s, {0.85f, 0.15f, 0.1f}, 0.0f, 0.6f),
      at({0.0f, 0.25f, 0.9f}));
  t.camera = lookAt({0.0f, 1.9f, 5.2f}, {0.0f, 0.9f, 0.0f});
  useDefaultSetups(t);
  return t;
}

}  // namespace spec::passes_test

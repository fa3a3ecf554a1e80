#include "samples/demo/demo_meshes.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <vector>


namespace spec::demo {

namespace {

// One point of a profile in the (radius, height) half-plane, with the unit
// normal the surface has there (radial and height components).
struct ProfilePoint {
  glm::vec2 point;
  glm::vec2 normal;
};

// The surface of revolution of `profile` about +Y, `segments` around (the
// seam at +X, +Z a quarter of the way round), each triangle wound
// counter-clockwise seen from the side its vertices' normals point to. Rows
// that touch the axis make zero-area triangles, which are left out.
scene::Mesh revolve(const std::string& name, const std::vector<ProfilePoint>& profile, uint32_t segments) {
  scene::Mesh mesh;
  mesh.name = name;
  const uint32_t rows = uint32_t(profile.size());
  for (uint32_t i = 0; i < rows; ++i) {
    for (uint32_t j = 0; j <= segments; ++j) {
      const float phi = 6.2831853f * float(j) / float(segments);
      const glm::vec3 radial(std::cos(phi), 0.0f, std::sin(phi));
      const ProfilePoint& q = profile[i];
      const glm::vec3 normal = glm::normalize(q.normal.x * radial + glm::vec3(0.0f, q.normal.y, 0.0f));
      mesh.vertices.push_back({q.point.x * radial + glm::vec3(0.0f, q.point.y, 0.0f), normal,
                               {float(j) / float(segments), float(i) / float(rows - 1)}});
    }
  }
  const uint32_t row = segments + 1;
  auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
    const glm::vec3 pa = mesh.vertices[a].position, pb = mesh.vertices[b].position, pc = mesh.vertices[c].position;
    const glm::vec3 n = glm::cross(pb - pa, pc - pa);
    if (glm::dot(n, n) == 0.0f) return;  // at the axis
    if (glm::dot(n, mesh.vertices[a].normal) < 0.0f) std::swap(b, c);
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  };
  for (uint32_t i = 0; i + 1 < rows; ++i)
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      triangle(a, c, b);
      triangle(b, c, d);
    }
  return mesh;
}

// Samples the cubic Bezier curve a-b-c-d at `steps` + 1 evenly spaced
// parameters (the first left out when `skipFirst`: it ends the previous
// curve), with the normal on the left of the direction of travel.
void appendBezier(std::vector<ProfilePoint>& profile, glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d,
                  uint32_t steps, bool skipFirst) {
  for (uint32_t k = skipFirst ? 1 : 0; k <= steps; ++k) {
    const float t = float(k) / float(steps), s = 1.0f - t;
    const glm::vec2 point = s * s * s * a + 3.0f * s * s * t * b + 3.0f * s * t * t * c + t * t * t * d;
    const glm::vec2 tangent = 3.0f * (s * s * (b - a) + 2.0f * s * t * (c - b) + t * t * (d - c));
    profile.push_back({point, glm::normalize(glm::vec2(-tangent.y, tangent.x))});
  }
}

}  // namespace

scene::Mesh makeSphericalCap(float radius, float halfAngle, uint32_t segments, uint32_t rings) {
  std::vector<ProfilePoint> profile;
  for (uint32_t i = 0; i <= rings; ++i) {
    const float theta = halfAngle * float(i) / float(rings);
    // The inward normal: the concave side is the front.
    profile.push_back({radius * glm::vec2(std::sin(theta), -std::cos(theta)), {-std::sin(theta), std::cos(theta)}});
  }
  return revolve("spherical cap", profile, segments);
}

// The dome's apex, Newell units: the knob's foot (radius 0.2 at height 2.7)
// rests just inside it.
constexpr float kKettleDomeApex = 2.71f;

scene::Mesh makeKettleBody(uint32_t segments, uint32_t stepsPerCurve) {
  // From the apex down: the dome, Newell's upper body, a convex foot and the
  // flat bottom, as (radius, height) control points; each curve leaves in the
  // direction the previous one arrived, so the profile is tangent-continuous,
  // and every control polygon turns the same way, so it is convex.
  const glm::vec2 top(1.5f, 2.4f), towardsTop(-0.25f, 0.525f);  // the body's top edge, its tangent upwards
  std::vector<ProfilePoint> profile;
  // The dome's last three control points lie on the body's straight top, as
  // the body's first three do: no curvature on either side of the seam (with
  // a jump of curvature there, the solve from the arc start stalled beside two
  // reflections at the seam over the demo's camera move).
  const glm::vec2 domeShoulder = top + ((kKettleDomeApex - top.y) / towardsTop.y) * towardsTop;
  appendBezier(profile, {0.0f, kKettleDomeApex}, domeShoulder, top + 0.25f * towardsTop, top, stepsPerCurve, false);
  appendBezier(profile, top, {1.75f, 1.875f}, {2.0f, 1.35f}, {2.0f, 0.9f}, stepsPerCurve, true);
  appendBezier(profile, {2.0f, 0.9f}, {2.0f, 0.35f}, {1.7f, 0.0f}, {1.2f, 0.0f}, stepsPerCurve, true);
  appendBezier(profile, {1.2f, 0.0f}, {0.8f, 0.0f}, {0.4f, 0.0f}, {0.0f, 0.0f}, stepsPerCurve, true);
  return revolve("kettle body", profile, segments);
}

namespace {

scene::Texture blankTexture(const std::string& name, uint32_t size) {
  scene::Texture texture;
  texture.name = name;
  texture.width = size;
  texture.height = size;
  texture.rgba8.resize(size_t(size) * size * 4);
  return texture;
}

void setTexel(scene::Texture& texture, uint32_t x, uint32_t y, glm::u8vec3 color) {
  uint8_t* texel = &texture.rgba8[(size_t(y) * texture.width + x) * 4];
  texel[0] = color.r;
  texel[1] = color.g;
  texel[2] = color.b;
  texel[3] = 255;
}

}  // namespace

scene::Texture makeCheckerTexture(const std::string& name, uint32_t size, uint32_t cells,
                                  glm::u8vec3 a, glm::u8vec3 b) {
  scene::Texture texture = blankTexture(name, size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x)
      setTexel(texture, x, y, ((x * cells / size) + (y * cells / size)) % 2 ? a : b);
  return texture;
}

scene::Texture makeGrainTexture(const std::string& name, uint32_t size, glm::u8vec3 light,
                                glm::u8vec3 dark) {
  scene::Texture texture = blankTexture(name, size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      const float u = float(x) / float(size), v = float(y) / float(size);
      const float band = 0.5f + 0.5f * std::sin(40.0f * v + 3.0f * std::sin(6.2831853f * 2.0f * u));
      const glm::vec3 mixed = glm::mix(glm::vec3(dark), glm::vec3(light), band * band);
      setTexel(texture, x, y, glm::u8vec3(glm::round(mixed)));
    }
  return texture;
}

}  // namespace spec::demo

#include "samples/demo/demo_meshes.h"

#include <algorithm>
#include <utility>
#include <cmath>
#include <vector>


namespace spec::demo {

scene::Mesh makeSphericalCap(float radius, float halfAngle, uint32_t segments, uint32_t rings) {
  scene::Mesh cap;
  cap.name = "spherical cap";
  for (uint32_t i = 0; i <= rings; ++i) {
    const float theta = halfAngle * float(i) / float(rings);
    for (uint32_t j = 0; j <= segments; ++j) {
      const float phi = 6.2831853f * float(j) / float(segments);
      const glm::vec3 d(std::sin(theta) * std::cos(phi), -std::cos(theta), std::sin(theta) * std::sin(phi));
      cap.vertices.push_back({radius * d, -d, {float(j) / float(segments), float(i) / float(rings)}});
    }
  }
  const uint32_t row = segments + 1;
  auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
    const glm::vec3 pa = cap.vertices[a].position, pb = cap.vertices[b].position, pc = cap.vertices[c].position;
    const glm::vec3 n = glm::cross(pb - pa, pc - pa);
    if (glm::dot(n, n) == 0.0f) return;  // at the pole
    // Counter-clockwise seen from inside: the face normal points inwards.
    if (glm::dot(n, cap.vertices[a].normal) < 0.0f) std::swap(b, c);
    cap.indices.insert(cap.indices.end(), {a, b, c});
  };
  for (uint32_t i = 0; i < rings; ++i)
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      triangle(a, c, b);
      triangle(b, c, d);
    }
  return cap;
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

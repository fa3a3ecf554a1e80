#include "engine/scene/procedural.h"

#include <cmath>
#include <string>

#include "engine/base/error.h"

namespace spec::scene {

namespace {

constexpr float kPi = 3.14159265358979f;

void requirePositive(const char* function, const char* what, float value) {
  if (!(value > 0.0f) || !std::isfinite(value))
    fail(function, std::string(what) + " must be positive and finite, got " + std::to_string(value));
}

void requireAtLeast(const char* function, const char* what, uint32_t value, uint32_t minimum) {
  if (value < minimum)
    fail(function, std::string(what) + " must be at least " + std::to_string(minimum) + ", got " +
                       std::to_string(value));
}

// Triangles of a (columns + 1) x (rows + 1) vertex grid stored row by row, for
// surfaces where the step to the next column, crossed with the step to the next
// row, points outward; poleFirst/poleLast drop the triangles that collapse at a
// pole in the first or the last row.
void gridTriangles(Mesh& mesh, uint32_t columns, uint32_t rows, bool poleFirst, bool poleLast) {
  for (uint32_t i = 0; i < rows; ++i) {
    for (uint32_t j = 0; j < columns; ++j) {
      const uint32_t a = i * (columns + 1) + j, c = a + 1;
      const uint32_t b = a + columns + 1, d = b + 1;
      if (!(poleFirst && i == 0)) mesh.indices.insert(mesh.indices.end(), {a, c, b});
      if (!(poleLast && i + 1 == rows)) mesh.indices.insert(mesh.indices.end(), {c, d, b});
    }
  }
}

}  // namespace

Mesh makePlane(float size, uint32_t subdivisions) {
  requirePositive("makePlane", "size", size);
  requireAtLeast("makePlane", "subdivisions", subdivisions, 1);
  Mesh mesh;
  mesh.name = "plane";
  const uint32_t n = subdivisions;
  for (uint32_t j = 0; j <= n; ++j) {
    for (uint32_t i = 0; i <= n; ++i) {
      const glm::vec2 uv(float(i) / float(n), float(j) / float(n));
      mesh.vertices.push_back(
          {glm::vec3((uv.x - 0.5f) * size, 0.0f, (uv.y - 0.5f) * size), glm::vec3(0, 1, 0), uv});
    }
  }
  // Rows run along +Z and columns along +X: cross(+X, +Z) points down, the
  // opposite of gridTriangles' convention, so the triangles are listed here.
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  return mesh;
}

Mesh makeBox(const glm::vec3& halfExtents, uint32_t subdivisions) {
  requirePositive("makeBox", "halfExtents.x", halfExtents.x);
  requirePositive("makeBox", "halfExtents.y", halfExtents.y);
  requirePositive("makeBox", "halfExtents.z", halfExtents.z);
  requireAtLeast("makeBox", "subdivisions", subdivisions, 1);
  Mesh mesh;
  mesh.name = "box";
  // Per face: the normal and two axes with cross(u, v) == normal, so a grid
  // cell's corners in (u, v) order are counter-clockwise seen from outside.
  const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  const glm::vec3 faces[6][3] = {{X, Y, Z},  {-X, Z, Y}, {Y, Z, X},
                                 {-Y, X, Z}, {Z, X, Y},  {-Z, Y, X}};
  const uint32_t side = subdivisions + 1;
  for (const auto& face : faces) {
    const glm::vec3 &n = face[0], &u = face[1], &v = face[2];
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (uint32_t j = 0; j < side; ++j) {
      for (uint32_t i = 0; i < side; ++i) {
        const glm::vec2 uv(float(i) / float(subdivisions), float(j) / float(subdivisions));
        const glm::vec2 s = 2.0f * uv - 1.0f;
        mesh.vertices.push_back({(n + s.x * u + s.y * v) * halfExtents, n, uv});
      }
    }
    for (uint32_t j = 0; j < subdivisions; ++j) {
      for (uint32_t i = 0; i < subdivisions; ++i) {
        const uint32_t corner = base + j * side + i;
        mesh.indices.insert(mesh.indices.end(),
                            {corner, corner + 1, corner + side + 1, corner, corner + side + 1, corner + side});
      }
    }
  }
  return mesh;
}

Mesh makeUvSphere(float radius, uint32_t segments, uint32_t rings) {
  requirePositive("makeUvSphere", "radius", radius);
  requireAtLeast("makeUvSphere", "segments", segments, 3);
  requireAtLeast("makeUvSphere", "rings", rings, 2);
  Mesh mesh;
  mesh.name = "sphere";
  for (uint32_t i = 0; i <= rings; ++i) {
    const float theta = kPi * float(i) / float(rings);  // from the +Y pole
    for (uint32_t j = 0; j <= segments; ++j) {
      const float phi = 2.0f * kPi * float(j) / float(segments);
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
      mesh.vertices.push_back(
          {radius * n, n, glm::vec2(float(j) / float(segments), float(i) / float(rings))});
    }
  }
  gridTriangles(mesh, segments, rings, true, true);
  return mesh;
}

Mesh makeTorus(float majorRadius, float minorRadius, uint32_t segments, uint32_t sides) {
  requirePositive("makeTorus", "majorRadius", majorRadius);
  requirePositive("makeTorus", "minorRadius", minorRadius);
  if (!(minorRadius < majorRadius))
    fail("makeTorus", "minorRadius must be smaller than majorRadius (the tube would self-intersect)");
  requireAtLeast("makeTorus", "segments", segments, 3);
  requireAtLeast("makeTorus", "sides", sides, 3);
  Mesh mesh;
  mesh.name = "torus";
  for (uint32_t i = 0; i <= segments; ++i) {
    const float u = 2.0f * kPi * float(i) / float(segments);  // around the Y axis
    for (uint32_t j = 0; j <= sides; ++j) {
      const float v = 2.0f * kPi * float(j) / float(sides);  // around the tube
      const glm::vec3 n(std::cos(v) * std::cos(u), std::sin(v), std::cos(v) * std::sin(u));
      const glm::vec3 center(majorRadius * std::cos(u), 0.0f, majorRadius * std::sin(u));
      mesh.vertices.push_back({center + minorRadius * n, n,
                               glm::vec2(float(i) / float(segments), float(j) / float(sides))});
    }
  }
  gridTriangles(mesh, sides, segments, false, false);
  return mesh;
}

}  // namespace spec::scene

// The Utah teapot from Newell's Bézier patches.
//
// Two changes to the data make the body a closed surface that is star-shaped
// around a point on its axis, which the reflection solver requires:
// - the rim patches (0-3) curl inward over the lid, so a ray from any interior
//   point crosses them three times: they are left out, and a flat ring joins
//   the lid's outer edge (radius 1.3) to the top of the body (radius 1.5);
// - the knob (patches 20-23) is a bulb that overhangs its neck: it becomes its
//   own mesh, and a flat disc caps the lid at the neck (radius 0.2).
// Newell's data also leaves the gap between lid and body open, which the ring
// closes. The ring and disc are bicubic patches too (ruled between two rows of
// control points), so every part goes through one tessellator.
#include <array>
#include <cmath>

#include "engine/base/error.h"
#include "engine/scene/mesh_tools.h"
#include "engine/scene/procedural.h"

namespace spec::scene {

namespace {

#include "engine/scene/teapot_data.inc"

using Patch = std::array<glm::vec3, 16>;  // row-major 4x4 control points, Y up
using Row = std::array<glm::vec3, 4>;

// Newell's data is Z up; rotating -90 degrees about X makes it Y up and keeps
// it right-handed (the spout stays on +X).
glm::vec3 toYUp(const float p[3]) { return {p[0], p[2], -p[1]}; }

Patch dataPatch(int index) {
  Patch patch;
  for (int k = 0; k < 16; ++k) patch[k] = toYUp(kTeapotVertices[kTeapotPatches[index][k] - 1]);
  return patch;
}

Row patchRow(const Patch& patch, int row) {
  return {patch[row * 4], patch[row * 4 + 1], patch[row * 4 + 2], patch[row * 4 + 3]};
}

// The ruled surface from one cubic curve to another: control rows spaced
// evenly on the segments between them give a linear blend.
Patch ruledPatch(const Row& from, const Row& to) {
  Patch patch;
  for (int i = 0; i < 4; ++i) {
    const float t = float(i) / 3.0f;
    for (int j = 0; j < 4; ++j) patch[i * 4 + j] = (1.0f - t) * from[j] + t * to[j];
  }
  return patch;
}

void bernstein(float t, float value[4], float derivative[4]) {
  const float s = 1.0f - t;
  value[0] = s * s * s;
  value[1] = 3.0f * t * s * s;
  value[2] = 3.0f * t * t * s;
  value[3] = t * t * t;
  derivative[0] = -3.0f * s * s;
  derivative[1] = 3.0f * s * s - 6.0f * t * s;
  derivative[2] = 6.0f * t * s - 3.0f * t * t;
  derivative[3] = 3.0f * t * t;
}

struct SurfacePoint {
  glm::vec3 position, dPdu, dPdv;
};

// u runs along the rows (down the teapot), v along each row (around it).
SurfacePoint evaluate(const Patch& patch, float u, float v) {
  float bu[4], du[4], bv[4], dv[4];
  bernstein(u, bu, du);
  bernstein(v, bv, dv);
  SurfacePoint point{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
  for (int i = 0; i < 4; ++i) {
    glm::vec3 rowPoint(0.0f), rowTangent(0.0f);
    for (int j = 0; j < 4; ++j) {
      rowPoint += bv[j] * patch[i * 4 + j];
      rowTangent += dv[j] * patch[i * 4 + j];
    }
    point.position += bu[i] * rowPoint;
    point.dPdu += du[i] * rowPoint;
    point.dPdv += bu[i] * rowTangent;
  }
  return point;
}

// The outward unit normal, cross(dP/dv, dP/du) for Newell's orientation. At a
// degenerate point (a pole, where a whole row of control points coincides) the
// cross product vanishes; the normal is then taken a little way into the patch.
glm::vec3 outwardNormal(const Patch& patch, float u, float v) {
  constexpr float kNudge = 1e-3f;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const SurfacePoint p = evaluate(patch, u, v);
    const glm::vec3 n = glm::cross(p.dPdv, p.dPdu);
    const float scale = glm::length(p.dPdu) * glm::length(p.dPdv);
    if (glm::length(n) > 1e-6f * scale && glm::length(n) > 0.0f) return glm::normalize(n);
    u += (u < 0.5f ? kNudge : -kNudge) * float(attempt + 1);
    v += (v < 0.5f ? kNudge : -kNudge) * float(attempt + 1);
  }
  fail("makeTeapot", "a patch has no tangent plane near its corner");
}

void tessellate(const Patch& patch, uint32_t n, Mesh& mesh) {
  const uint32_t base = uint32_t(mesh.vertices.size());
  for (uint32_t i = 0; i <= n; ++i) {
    for (uint32_t j = 0; j <= n; ++j) {
      const float u = float(i) / float(n), v = float(j) / float(n);
      mesh.vertices.push_back({evaluate(patch, u, v).position, outwardNormal(patch, u, v),
                               glm::vec2(v, u)});
    }
  }
  // cross(next column, next row) points outward: (a, c, b) is counter-clockwise.
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = 0; j < n; ++j) {
      const uint32_t a = base + i * (n + 1) + j, c = a + 1, b = a + n + 1, d = b + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, c, d, b});
    }
  }
}

// Seam vertices are evaluated from identical (or reversed) control points, so
// they agree to rounding; a tolerance far below the vertex spacing welds them.
constexpr float kWeldTolerance = 1e-5f;

Mesh meshFromPatches(const char* name, const std::vector<Patch>& patches, uint32_t n) {
  Mesh mesh;
  mesh.name = name;
  for (const Patch& patch : patches) tessellate(patch, n, mesh);
  weldVertices(mesh, kWeldTolerance);
  return mesh;
}

std::vector<Patch> dataPatches(int first, int count) {
  std::vector<Patch> patches;
  for (int k = first; k < first + count; ++k) patches.push_back(dataPatch(k));
  return patches;
}

}  // namespace

glm::vec3 teapotBodyCenter() { return {0.0f, 1.25f, 0.0f}; }

Teapot makeTeapot(uint32_t tessellation) {
  if (tessellation < 1) fail("makeTeapot", "tessellation must be at least 1, got 0");
  constexpr int kBody = 4, kLid = 24, kBottom = 28, kKnob = 20, kHandle = 12, kSpout = 16;
  std::vector<Patch> body = dataPatches(kBody, 8);
  for (const Patch& p : dataPatches(kLid, 4)) body.push_back(p);
  for (const Patch& p : dataPatches(kBottom, 4)) body.push_back(p);
  // The lid's first row is the neck circle; the disc's centre is on the axis at
  // its height. Lid quadrant k and body quadrant k run the same way around the
  // axis, so the disc and the ring are oriented like the lid (facing up).
  const glm::vec3 neckCenter(0.0f, patchRow(dataPatch(kLid), 0)[0].y, 0.0f);
  for (int k = 0; k < 4; ++k) {
    const Patch lid = dataPatch(kLid + k);
    const Patch top = dataPatch(kBody + k);
    body.push_back(ruledPatch({neckCenter, neckCenter, neckCenter, neckCenter}, patchRow(lid, 0)));
    body.push_back(ruledPatch(patchRow(lid, 3), patchRow(top, 0)));
  }
  Teapot teapot;
  teapot.body = meshFromPatches("teapot body", body, tessellation);
  teapot.knob = meshFromPatches("teapot knob", dataPatches(kKnob, 4), tessellation);
  teapot.handle = meshFromPatches("teapot handle", dataPatches(kHandle, 4), tessellation);
  teapot.spout = meshFromPatches("teapot spout", dataPatches(kSpout, 4), tessellation);
  return teapot;
}

}  // namespace spec::scene

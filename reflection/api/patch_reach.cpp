#include "reflection/api/patch_reach.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "reflection/api/reflector_patches.h"

namespace spec::reflection::api {
namespace {

constexpr float kPi = 3.14159265f;
// The filter keeps an answer whose texel is within one of the patch's (up to
// 2.2 texel widths from a texel centre on the patch), and the solver's normal
// interpolates the texels about its point: 4 texels hold both.
constexpr float kSlackTexels = 4.0f;
// What the mesh's own normals (the cube map's, interpolated) may turn from
// its area-weighted and facet normals, and the gradient's interpolation
// between texels: 3 degrees.
constexpr float kNormalSlack = 0.0524f;
// The cube map's r between texels strays from the triangles: 1% of the
// mesh's size about O to spare.
constexpr float kPositionSlack = 0.01f;
// The solver stops within a quarter pixel of the stationary point, and float
// rounding: radians to spare in the angle tests.
constexpr float kAngleSlack = 0.01f;

float angleBetween(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A cone about the unit sum of `units` holding them all (any direction when
// they cancel out).
std::pair<glm::vec3, float> coneOf(const std::vector<glm::vec3>& units) {
  glm::vec3 sum(0.0f);
  for (const glm::vec3& u : units) sum += u;
  const float length = glm::length(sum);
  if (!(length > 1e-3f)) return {glm::vec3(0.0f, 0.0f, 1.0f), kPi};
  const glm::vec3 axis = sum / length;
  float half = 0.0f;
  for (const glm::vec3& u : units) half = std::max(half, angleBetween(axis, u));
  return {axis, half};
}

// Splits triangles [first, end) of `list` at the middle of the key that
// spreads most (not its median: a fan about a pole would make long wedges),
// `depth` times, into runs.
using Key = std::array<float, 6>;
void cutIntoRuns(std::vector<uint32_t>& list, size_t first, size_t end, int depth, const std::vector<Key>& keys,
                 std::vector<std::pair<size_t, size_t>>& runs) {
  if (depth == 0 || end - first < 2) {
    runs.emplace_back(first, end);
    return;
  }
  size_t widest = 0;
  float spread = -1.0f, middle = 0.0f;
  for (size_t d = 0; d < 6; ++d) {
    float lo = keys[list[first]][d], hi = lo;
    for (size_t j = first; j < end; ++j) lo = std::min(lo, keys[list[j]][d]), hi = std::max(hi, keys[list[j]][d]);
    if (hi - lo > spread) spread = hi - lo, widest = d, middle = 0.5f * (lo + hi);
  }
  const auto below = std::partition(list.begin() + long(first), list.begin() + long(end),
                                    [&](uint32_t t) { return keys[t][widest] < middle; });
  size_t cut = size_t(below - list.begin());
  if (cut == first || cut == end) cut = first + (end - first) / 2;  // all equal
  cutIntoRuns(list, first, cut, depth - 1, keys, runs);
  cutIntoRuns(list, cut, end, depth - 1, keys, runs);
}

// The mesh as the pieces are cut from it: per vertex its direction about O
// and area-weighted normal, per triangle a cone about O holding its
// directions (axis, half-angle) and its facet normal.
struct MeshAround {
  const float* positions;
  const uint32_t* indices;
  std::vector<glm::vec3> directions, normals;
  std::vector<glm::vec3> towards, facets;
  std::vector<float> spans;
  float widestSpan = 0.0f;
  float size = 0.0f;  // the farthest vertex from O
};

MeshAround meshAround(const float* positions, uint32_t vertexCount, const uint32_t* indices, uint32_t indexCount,
                      const glm::vec3& origin) {
  MeshAround m{positions, indices, {}, areaWeightedNormals(positions, vertexCount, indices, indexCount), {}, {}, {}};
  m.directions.resize(vertexCount);
  for (uint32_t v = 0; v < vertexCount; ++v) {
    const glm::vec3 d = vertexPosition(positions, v) - origin;
    m.size = std::max(m.size, glm::length(d));
    m.directions[v] = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec3(0.0f);
  }
  const uint32_t triangles = indexCount / 3;
  m.towards.resize(triangles);
  m.facets.resize(triangles);
  m.spans.resize(triangles);
  for (uint32_t t = 0; t < triangles; ++t) {
    const uint32_t* i = indices + 3 * t;
    const glm::vec3 a = vertexPosition(positions, i[0]), b = vertexPosition(positions, i[1]),
                    c = vertexPosition(positions, i[2]);
    const glm::vec3 facet = glm::cross(b - a, c - a);
    m.facets[t] = glm::length(facet) > 0.0f ? glm::normalize(facet) : glm::vec3(0.0f);
    const glm::vec3 axis = (a + b + c) / 3.0f - origin;
    m.towards[t] = glm::length(axis) > 0.0f ? glm::normalize(axis) : glm::vec3(0.0f, 0.0f, 1.0f);
    m.spans[t] = glm::length(axis) > 0.0f ? 0.0f : kPi;
    for (int k = 0; k < 3; ++k)
      m.spans[t] = std::max(m.spans[t], m.directions[i[k]] == glm::vec3(0.0f)
                                            ? kPi
                                            : angleBetween(m.towards[t], m.directions[i[k]]));
    m.widestSpan = std::max(m.widestSpan, m.spans[t]);
  }
  return m;
}

// The points and normals the solver can answer on a piece: its triangles',
// and those of the triangles whose directions about O come within `slack`
// of them, only as far into them as the slack reaches.
struct Gathered {
  std::vector<glm::vec3> points, normals;
};

void takeWhole(const MeshAround& m, uint32_t t, Gathered& g) {
  for (int c = 0; c < 3; ++c) {
    const uint32_t v = m.indices[3 * t + c];
    g.points.push_back(vertexPosition(m.positions, v));
    if (glm::length(m.normals[v]) > 0.0f) g.normals.push_back(m.normals[v]);
  }
  if (glm::length(m.facets[t]) > 0.0f) g.normals.push_back(m.facets[t]);
}

// Triangle t near the piece (`near` per corner: within the slack of it): a
// far corner is taken only as far as the slack reaches from a near one along
// their edge (1.5 times, for the edge's curve in directions), the normals
// interpolated as the cube map interpolates them.
void takeNear(const MeshAround& m, uint32_t t, const std::array<bool, 3>& near, float slack, Gathered& g) {
  if (!near[0] && !near[1] && !near[2]) return takeWhole(m, t, g);
  const uint32_t* i = m.indices + 3 * t;
  bool grazing = false;  // the cube build falls back on the facet where n . d is about 0
  for (int c = 0; c < 3; ++c) grazing = grazing || glm::dot(m.normals[i[c]], m.directions[i[c]]) < 0.05f;
  if (grazing && glm::length(m.facets[t]) > 0.0f) g.normals.push_back(m.facets[t]);
  for (int u = 0; u < 3; ++u) {
    if (!near[u]) continue;
    g.points.push_back(vertexPosition(m.positions, i[u]));
    if (glm::length(m.normals[i[u]]) > 0.0f) g.normals.push_back(m.normals[i[u]]);
    for (int v = 0; v < 3; ++v) {
      if (near[v]) continue;
      const float apart = angleBetween(m.directions[i[u]], m.directions[i[v]]);
      const float f = apart > 0.0f ? std::min(1.0f, 1.5f * slack / apart) : 1.0f;
      g.points.push_back(glm::mix(vertexPosition(m.positions, i[u]), vertexPosition(m.positions, i[v]), f));
      const glm::vec3 n = glm::mix(m.normals[i[u]], m.normals[i[v]], f);
      if (glm::length(n) > 0.0f) g.normals.push_back(glm::normalize(n));
    }
  }
}

PatchPiece pieceOf(const Gathered& g, float size) {
  PatchPiece piece;
  glm::vec3 lower(g.points[0]), upper(g.points[0]);
  for (const glm::vec3& p : g.points) lower = glm::min(lower, p), upper = glm::max(upper, p);
  piece.center = 0.5f * (lower + upper);
  for (const glm::vec3& p : g.points) piece.radius = std::max(piece.radius, glm::length(p - piece.center));
  piece.radius += kPositionSlack * size;
  const auto [axis, half] = coneOf(g.normals);
  piece.axis = axis;
  piece.halfAngle = std::min(half + kNormalSlack, kPi);
  return piece;
}

// The piece of triangles `own` (marked `mark` in `taken`).
PatchPiece gatherPiece(const MeshAround& m, const std::vector<uint32_t>& own, uint32_t mark,
                       std::vector<uint32_t>& taken, float slack) {
  Gathered g;
  std::vector<glm::vec3> directions;
  for (uint32_t t : own) {
    takeWhole(m, t, g);
    taken[t] = mark;
    for (int c = 0; c < 3; ++c) directions.push_back(m.directions[m.indices[3 * t + c]]);
  }
  const auto [seen, span] = coneOf(directions);
  const float reach = span + slack;
  const float quickCos = reach + m.widestSpan < kPi ? std::cos(reach + m.widestSpan) : -2.0f;
  const auto nearPiece = [&](const glm::vec3& d, float spread) {
    for (uint32_t s : own)
      if (angleBetween(m.towards[s], d) <= m.spans[s] + spread + slack) return true;
    return false;
  };
  for (uint32_t t = 0; t < uint32_t(m.towards.size()); ++t) {
    if (taken[t] == mark || glm::dot(seen, m.towards[t]) < quickCos) continue;
    if (!(angleBetween(seen, m.towards[t]) <= reach + m.spans[t]) || !nearPiece(m.towards[t], m.spans[t]))
      continue;
    std::array<bool, 3> near{};
    for (int c = 0; c < 3; ++c) near[c] = nearPiece(m.directions[m.indices[3 * t + c]], 0.0f);
    takeNear(m, t, near, slack, g);
  }
  return pieceOf(g, m.size);
}

}  // namespace

std::vector<std::vector<PatchPiece>> patchPieces(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                                                 uint32_t indexCount, const PatchSplit& split,
                                                 const glm::vec3& origin, uint32_t cubeFaceSize) {
  std::vector<std::vector<PatchPiece>> pieces(split.count);
  const uint32_t triangles = indexCount / 3;
  if (split.count < 2 || triangles == 0) return pieces;
  const MeshAround m = meshAround(positions, vertexCount, indices, indexCount, origin);
  // The key the pieces are cut by: the triangle's centre over the size, its facet normal.
  std::vector<Key> keys(triangles);
  for (uint32_t t = 0; t < triangles; ++t) {
    const glm::vec3 c = (vertexPosition(positions, indices[3 * t]) + vertexPosition(positions, indices[3 * t + 1]) +
                         vertexPosition(positions, indices[3 * t + 2])) /
                        (3.0f * std::max(m.size, 1e-30f));
    keys[t] = {c.x, c.y, c.z, m.facets[t].x, m.facets[t].y, m.facets[t].z};
  }
  // A texel spans at most 2 / faceSize radians (at a face's centre).
  const float slack = kSlackTexels * 2.0f / float(std::max(cubeFaceSize, 1u));
  std::vector<uint32_t> taken(triangles, 0);  // the piece a triangle was last taken by (from 1)
  uint32_t mark = 0;
  int depth = 0;
  while ((1u << (depth + 1)) <= kPiecesPerPatch) ++depth;
  for (uint32_t k = 1; k < split.count; ++k) {
    std::vector<uint32_t> list(split.order.begin() + split.firstTriangle[k],
                               split.order.begin() + split.firstTriangle[k] + split.triangleCount[k]);
    std::vector<std::pair<size_t, size_t>> runs;
    cutIntoRuns(list, 0, list.size(), depth, keys, runs);
    for (const auto& run : runs) {
      const std::vector<uint32_t> own(list.begin() + long(run.first), list.begin() + long(run.second));
      pieces[k].push_back(gatherPiece(m, own, ++mark, taken, slack));
    }
  }
  return pieces;
}

bool pieceMayFaceEye(const PatchPiece& piece, const glm::vec3& eye) {
  const glm::vec3 toEye = eye - piece.center;
  const float distance = glm::length(toEye);
  if (!(distance > piece.radius)) return true;
  const float beta = std::asin(piece.radius / distance);
  return angleBetween(piece.axis, toEye) < 0.5f * kPi + piece.halfAngle + beta + kAngleSlack;
}

bool pieceMayReflect(const PatchPiece& piece, const glm::vec3& eye, const glm::vec4& ball) {
  if (!(ball.w > 0.0f)) return true;
  if (!pieceMayFaceEye(piece, eye)) return false;
  const glm::vec3 fromEye = piece.center - eye;
  const float distance = glm::length(fromEye);
  if (!(distance > piece.radius)) return true;
  const glm::vec3 toBall = glm::vec3(ball) - piece.center;
  const float apart = glm::length(toBall), radii = ball.w + piece.radius;
  if (!(apart > radii)) return true;
  const float bound = std::asin(piece.radius / distance) + 2.0f * piece.halfAngle + std::asin(radii / apart) +
                      kAngleSlack;
  if (bound >= kPi) return true;
  return angleBetween(toBall, glm::reflect(fromEye / distance, piece.axis)) <= bound;
}

}  // namespace spec::reflection::api

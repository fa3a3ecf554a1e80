#include "reflection/solver/reflector_cube_map.h"

#include <cmath>
#include <limits>
#include <string>

#include "engine/base/error.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/shared_solver.h"

namespace spec::reflection {
namespace {

// Vulkan's cube-map face selection (spec table "Cube map face selection"):
// the major axis picks the face, the other two give (s, t) in [0, 1].
struct FaceCoordinate {
  uint32_t face;
  float s;
  float t;
};

FaceCoordinate selectFace(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  float sc, tc, major;
  uint32_t face;
  if (a.x >= a.y && a.x >= a.z) {
    major = a.x;
    face = d.x >= 0.0f ? 0 : 1;
    sc = d.x >= 0.0f ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    major = a.y;
    face = d.y >= 0.0f ? 2 : 3;
    sc = d.x;
    tc = d.y >= 0.0f ? d.z : -d.z;
  } else {
    major = a.z;
    face = d.z >= 0.0f ? 4 : 5;
    sc = d.z >= 0.0f ? d.x : -d.x;
    tc = -d.y;
  }
  return {face, 0.5f * (sc / major + 1.0f), 0.5f * (tc / major + 1.0f)};
}

// Texel (x, y) of `face`; a texel beyond the face's edge is read from the
// adjacent face, where the extrapolated direction lands (seamless filtering).
glm::vec4 fetchSeamless(const ReflectorCubeMap& cube, uint32_t face, int x, int y) {
  const int n = int(cube.faceSize);
  if (x >= 0 && x < n && y >= 0 && y < n) return cube.texel(face, uint32_t(x), uint32_t(y));
  const glm::vec3 d = cubeFaceDirection(face, (float(x) + 0.5f) / float(n), (float(y) + 0.5f) / float(n));
  const FaceCoordinate c = selectFace(d);
  const int nx = glm::clamp(int(std::floor(c.s * float(n))), 0, n - 1);
  const int ny = glm::clamp(int(std::floor(c.t * float(n))), 0, n - 1);
  return cube.texel(c.face, uint32_t(nx), uint32_t(ny));
}


}  // namespace

void checkCubeFaceSize(uint32_t faceSize) {
  if (faceSize < 2 || faceSize > 4096)
    fail("cube map", "face size " + std::to_string(faceSize) + " is outside 2..4096");
}

glm::vec3 cubeFaceDirection(uint32_t face, float s, float t) {
  const float sc = 2.0f * s - 1.0f;
  const float tc = 2.0f * t - 1.0f;
  switch (face) {
    case 0: return {1.0f, -tc, -sc};
    case 1: return {-1.0f, -tc, sc};
    case 2: return {sc, 1.0f, tc};
    case 3: return {sc, -1.0f, -tc};
    case 4: return {sc, -tc, 1.0f};
    default: return {-sc, -tc, -1.0f};
  }
}

glm::vec4 sampleCubeMap(const ReflectorCubeMap& cube, const glm::vec3& d) {
  const FaceCoordinate c = selectFace(d);
  const float u = c.s * float(cube.faceSize) - 0.5f;
  const float v = c.t * float(cube.faceSize) - 0.5f;
  // A non-finite direction (an iteration that ran off) names no texel; the
  // int conversion below would be undefined. NaN goes back, for the solver's
  // own checks to classify, as a GPU's lookup would give no usable texel.
  if (!std::isfinite(u) || !std::isfinite(v)) return glm::vec4(std::numeric_limits<float>::quiet_NaN());
  const float x0 = std::floor(u);
  const float y0 = std::floor(v);
  const float fx = u - x0;
  const float fy = v - y0;
  const int x = int(x0);
  const int y = int(y0);
  const glm::vec4 top = glm::mix(fetchSeamless(cube, c.face, x, y), fetchSeamless(cube, c.face, x + 1, y), fx);
  const glm::vec4 bottom =
      glm::mix(fetchSeamless(cube, c.face, x, y + 1), fetchSeamless(cube, c.face, x + 1, y + 1), fx);
  return glm::mix(top, bottom, fy);
}

ReflectorCubeMap buildCubeMap(const ReflectorModel& analytic, uint32_t faceSize) {
  if (analytic.evaluation == ReflectorEvaluation::CubeMap)
    fail("cube map", "can only be built from an analytic reflector");
  const gpu_shared::SolverParams params = makeSolverParams(analytic, SolverView{}, SolverOptions{}, 0);
  return fillCubeMap(faceSize, analytic.origin, [&](const glm::vec3& d) {
    const gpu_shared::SurfaceSample s = gpu_shared::evaluateSurface(params, d, nullptr);
    return glm::vec4(s.radius, s.radiusGradient);
  });
}

ReflectorCubeMap buildCubeMap(const RevolutionProfile& profile, const glm::vec3& origin, uint32_t faceSize) {
  const float axisLength = glm::length(profile.axis);
  if (!(axisLength > 0.0f) || !std::isfinite(axisLength)) fail("surface of revolution", "axis must be non-zero");
  const glm::vec3 axis = profile.axis / axisLength;
  const glm::vec4 k = profile.coefficients;
  return fillCubeMap(faceSize, origin, [&](const glm::vec3& d) {
    const float c = glm::dot(d, axis);
    const float r = k.x + c * (k.y + c * (k.z + c * k.w));
    const float dr = k.y + c * (2.0f * k.z + c * 3.0f * k.w);
    if (!(r > 0.0f)) fail("surface of revolution", "radius is not positive at cos(angle) = " + std::to_string(c));
    // grad of c = d . axis on the unit sphere is the tangent part of the axis.
    return glm::vec4(r, dr * (axis - c * d));
  });
}

}  // namespace spec::reflection

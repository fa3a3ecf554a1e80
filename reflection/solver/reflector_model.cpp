#include "reflection/solver/reflector_model.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection {

ReflectorModel analyticReflector(const Ellipsoid& ellipsoid, const glm::vec3& origin, MirrorSide side) {
  const glm::vec3 r = ellipsoid.radii;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(r[i]) || !(r[i] > 0.0f)) fail("reflector", "ellipsoid radii must be positive and finite");
  }
  // The solver squares r(d) and |M d| (M = diag(1/radii) axes^T) in float:
  // radii outside [1/max, max] of SPEC_SOLVER_MAX_COORDINATE, or more than
  // 1e6 apart, overflow them (a 1 x 1.3e38 ellipsoid placed P at infinity).
  const float largestRadius = glm::max(r.x, glm::max(r.y, r.z));
  const float smallestRadius = glm::min(r.x, glm::min(r.y, r.z));
  if (largestRadius > SPEC_SOLVER_MAX_COORDINATE || smallestRadius < 1.0f / SPEC_SOLVER_MAX_COORDINATE ||
      largestRadius > 1.0e6f * smallestRadius)
    fail("reflector", "ellipsoid radii " + std::to_string(smallestRadius) + " to " + std::to_string(largestRadius) +
                          " are beyond the solver's float range (1e-18 to 1e18, at most 1e6 apart)");
  const glm::vec3 local = (glm::transpose(ellipsoid.axes) * (origin - ellipsoid.center)) / r;
  if (!(glm::dot(local, local) < 1.0f))
    fail("reflector", "centre O lies outside its ellipsoid, so the surface is not star-shaped around O");
  ReflectorModel model;
  model.side = side;
  model.origin = origin;
  model.ellipsoid = ellipsoid;
  const float largest = glm::max(r.x, glm::max(r.y, r.z));
  const float smallest = glm::min(r.x, glm::min(r.y, r.z));
  const bool sphere = largest - smallest <= 1e-6f * largest;
  const bool centred = glm::length(origin - ellipsoid.center) <= 1e-6f * largest;
  model.evaluation = sphere && centred ? ReflectorEvaluation::Sphere : ReflectorEvaluation::Ellipsoid;
  return model;
}

ReflectorModel cubeMapReflector(std::shared_ptr<const ReflectorCubeMap> cubeMap, MirrorSide side) {
  if (!cubeMap || cubeMap->faceSize == 0) fail("reflector", "empty cube map");
  ReflectorModel model;
  model.evaluation = ReflectorEvaluation::CubeMap;
  model.side = side;
  model.origin = cubeMap->origin;
  model.cubeMap = std::move(cubeMap);
  return model;
}

glm::vec4 clipToBounds(const Ellipsoid& ellipsoid, const glm::vec3& origin, const glm::vec3& boundsMin,
                       const glm::vec3& boundsMax) {
  glm::vec4 clip(0.0f);
  float deepestCut = 0.0f;
  for (int axis = 0; axis < 3; ++axis) {
    // The ellipsoid's half extent along a world axis: |diag(radii) axes^T e_axis|.
    float halfExtent = 0.0f;
    for (int j = 0; j < 3; ++j) {
      const float reach = ellipsoid.axes[j][axis] * ellipsoid.radii[j];
      halfExtent += reach * reach;
    }
    halfExtent = std::sqrt(halfExtent);
    const float low = ellipsoid.center[axis] - halfExtent;
    const float high = ellipsoid.center[axis] + halfExtent;
    const float threshold = 0.02f * halfExtent;  // 1% of the full extent
    glm::vec3 n(0.0f);
    n[axis] = 1.0f;
    if (high - boundsMax[axis] > std::max(threshold, deepestCut)) {
      deepestCut = high - boundsMax[axis];
      clip = glm::vec4(n, boundsMax[axis] - origin[axis]);
    }
    if (boundsMin[axis] - low > std::max(threshold, deepestCut)) {
      deepestCut = boundsMin[axis] - low;
      clip = glm::vec4(-n, origin[axis] - boundsMin[axis]);
    }
  }
  return clip;
}

SolverView solverView(const scene::Camera& camera, uint32_t width, uint32_t height) {
  if (width == 0 || height == 0) fail("image size", "width and height must be positive");
  if (!(camera.yfovDegrees > 0.0f && camera.yfovDegrees < 180.0f))
    fail("camera", "vertical field of view must be in (0, 180) degrees");
  // Focal length in pixels; a pinhole's density grows as 1 / cos^2 off axis.
  const float focal = 0.5f * float(height) / std::tan(glm::radians(camera.yfovDegrees) * 0.5f);
  const float halfDiagonalSquared = 0.25f * (float(width) * float(width) + float(height) * float(height));
  return {camera.eye, focal + halfDiagonalSquared / focal};
}

gpu_shared::SolverParams makeSolverParams(const ReflectorModel& reflector, const SolverView& view,
                                          const SolverOptions& options, uint32_t vertexCount) {
  validateSolverOptions(options);
  if (!std::isfinite(view.eye.x) || !std::isfinite(view.eye.y) || !std::isfinite(view.eye.z))
    fail("camera", "eye position is not finite");
  // Beyond this, differences and squared lengths overflow float: the solver
  // would only answer invalid_input for every vertex.
  const glm::vec3 eyeMagnitude = glm::abs(view.eye);
  if (std::max(eyeMagnitude.x, std::max(eyeMagnitude.y, eyeMagnitude.z)) > SPEC_SOLVER_MAX_COORDINATE)
    fail("camera", "eye position beyond " + std::to_string(SPEC_SOLVER_MAX_COORDINATE) +
                       " from the origin, more than the solver's float range can take");
  if (!std::isfinite(view.pixelsPerRadian) || !(view.pixelsPerRadian > 0.0f))
    fail("camera", "pixels per radian must be positive");
  if (reflector.evaluation == ReflectorEvaluation::CubeMap && !reflector.cubeMap)
    fail("reflector", "cube-map evaluation without a cube map");
  const glm::vec3 clipNormal(reflector.clip);
  const float clipLength = glm::length(clipNormal);
  if (!std::isfinite(reflector.clip.w) || !std::isfinite(clipLength) ||
      !(clipLength == 0.0f || std::abs(clipLength - 1.0f) <= 1e-4f))
    fail("reflector", "clip plane must have a unit (or zero) normal and a finite offset");

  gpu_shared::SolverParams p{};
  p.eye = glm::vec4(view.eye, view.pixelsPerRadian);
  p.origin = glm::vec4(reflector.origin, options.tolerancePx);
  const Ellipsoid& e = reflector.ellipsoid;
  p.shape = glm::vec4(e.center, e.radii.x);
  // Rows of M = diag(1/radii) axes^T are the axes scaled by 1/radius; their w
  // holds the clip's normal.
  p.toUnit0 = glm::vec4(e.axes[0] / e.radii.x, reflector.clip.x);
  p.toUnit1 = glm::vec4(e.axes[1] / e.radii.y, reflector.clip.y);
  p.toUnit2 = glm::vec4(e.axes[2] / e.radii.z, reflector.clip.z);
  p.kinds = glm::uvec4(uint32_t(options.kind), uint32_t(reflector.evaluation), uint32_t(reflector.side),
                       options.maxIterations);
  p.counts = glm::uvec2(vertexCount, 0u);
  p.clipOffset = reflector.clip.w;
  p.flags = SPEC_SOLVER_SHADOW_EXIT;
  return p;
}

}  // namespace spec::reflection

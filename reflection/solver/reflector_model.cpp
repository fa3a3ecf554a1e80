#include "reflection/solver/reflector_model.h"

#include <cmath>

#include "engine/base/error.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection {

ReflectorModel analyticReflector(const Ellipsoid& ellipsoid, const glm::vec3& origin, MirrorSide side) {
  const glm::vec3 r = ellipsoid.radii;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(r[i]) || !(r[i] > 0.0f)) fail("reflector", "ellipsoid radii must be positive and finite");
  }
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
  if (!std::isfinite(view.pixelsPerRadian) || !(view.pixelsPerRadian > 0.0f))
    fail("camera", "pixels per radian must be positive");
  if (reflector.evaluation == ReflectorEvaluation::CubeMap && !reflector.cubeMap)
    fail("reflector", "cube-map evaluation without a cube map");

  gpu_shared::SolverParams p{};
  p.eye = glm::vec4(view.eye, view.pixelsPerRadian);
  p.origin = glm::vec4(reflector.origin, options.tolerancePx);
  const Ellipsoid& e = reflector.ellipsoid;
  p.shape = glm::vec4(e.center, e.radii.x);
  // Rows of M = diag(1/radii) axes^T are the axes scaled by 1/radius.
  p.toUnit0 = glm::vec4(e.axes[0] / e.radii.x, 0.0f);
  p.toUnit1 = glm::vec4(e.axes[1] / e.radii.y, 0.0f);
  p.toUnit2 = glm::vec4(e.axes[2] / e.radii.z, 0.0f);
  p.kinds = glm::uvec4(uint32_t(options.kind), uint32_t(reflector.evaluation), uint32_t(reflector.side),
                       options.maxIterations);
  p.counts = glm::uvec4(vertexCount, 0u, 0u, 0u);
  return p;
}

}  // namespace spec::reflection

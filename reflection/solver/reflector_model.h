#pragma once
// The reflector as the solver evaluates it: closed form for analytic shapes
// (the fast path, no texture) or the RGBA32F cube map of r and grad r, and the
// SolverParams block that one dispatch or CPU solve reads.
#include <cstdint>
#include <memory>

#include <glm/glm.hpp>

#include "engine/scene/camera.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/solver_options.h"
#include "shared/solver_types.h"

namespace spec::reflection {

struct ReflectorCubeMap;

enum class ReflectorEvaluation : uint32_t {
  Sphere = SPEC_REFLECTOR_SPHERE,        // O at the centre: r constant
  Ellipsoid = SPEC_REFLECTOR_ELLIPSOID,  // any O inside
  CubeMap = SPEC_REFLECTOR_CUBE_MAP,
};

enum class MirrorSide : uint32_t {
  Outside = SPEC_MIRROR_OUTSIDE,  // convex mirror, E and V outside
  Inside = SPEC_MIRROR_INSIDE,    // concave: the inner face reflects, E and V inside
};

struct ReflectorModel {
  ReflectorEvaluation evaluation = ReflectorEvaluation::Sphere;
  MirrorSide side = MirrorSide::Outside;
  glm::vec3 origin{0.0f};  // O, world space
  Ellipsoid ellipsoid;     // Sphere and Ellipsoid evaluation
  std::shared_ptr<const ReflectorCubeMap> cubeMap;  // CubeMap evaluation
  // An open reflector (a bowl) is the part n . (P - O) <= clip.w of the surface
  // above, n = clip.xyz a unit vector; n = 0 (the default): the closed surface.
  // The solver reports a P beyond the plane as no reflection.
  glm::vec4 clip{0.0f};
};

// The clip of an open reflector whose instance covers only the world-space box
// [boundsMin, boundsMax] of its fitted `ellipsoid` seen from `origin`: the one
// face of the box that cuts the most off the ellipsoid's own bounding box
// (more than 1% of its extent), as the plane n . (P - origin) <= offset;
// zero when the box holds the whole ellipsoid.
glm::vec4 clipToBounds(const Ellipsoid& ellipsoid, const glm::vec3& origin, const glm::vec3& boundsMin,
                       const glm::vec3& boundsMax);

// The closed-form model of an ellipsoid seen from `origin`; the sphere fast path
// when the radii are equal and O is the centre. Throws spec::Error when O is not
// strictly inside or the radii are not positive and finite.
ReflectorModel analyticReflector(const Ellipsoid& ellipsoid, const glm::vec3& origin,
                                 MirrorSide side = MirrorSide::Outside);

// Throws spec::Error for a null or empty cube map.
ReflectorModel cubeMapReflector(std::shared_ptr<const ReflectorCubeMap> cubeMap,
                                MirrorSide side = MirrorSide::Outside);

// Where the solver looks from and how it measures pixels.
struct SolverView {
  glm::vec3 eye{0.0f};
  float pixelsPerRadian = 1.0f;  // the largest angular pixel density over the image
};

// The camera's eye and its pixel density at the image corners (where a pinhole
// image is densest), so steps measured with it are never under-estimated.
SolverView solverView(const scene::Camera& camera, uint32_t width, uint32_t height);

// Throws spec::Error for a non-finite eye, a non-positive pixel density, or
// options that validateSolverOptions refuses.
gpu_shared::SolverParams makeSolverParams(const ReflectorModel& reflector, const SolverView& view,
                                          const SolverOptions& options, uint32_t vertexCount);

}  // namespace spec::reflection

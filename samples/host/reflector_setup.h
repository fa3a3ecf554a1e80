#pragma once
// What the reflection methods need to know about each reflector of a scene: its
// exact surface, the model the solver evaluates, and its world bounds (for the
// on-screen test that makes an off-screen reflector cost nothing). CPU only.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/reflector_model.h"

namespace spec::reflection {

struct ReflectorSetup {
  ReflectorSurface surface;  // instance, shape, fitted ellipsoid, centre O
  ReflectorModel model;      // what the solver evaluates
  glm::vec3 boundsMin{0.0f};  // world-space bounds of the instance's vertices
  glm::vec3 boundsMax{0.0f};
};

// One setup per reflector of `scene` (findReflectors order), each seen from
// outside, with the solver's own choice of model (reflectorModel in
// reflection/solver/scene_solve.h): closed form for Sphere and Ellipsoid
// shapes, for Mesh shapes a cube map of r and grad r traced from the mesh with
// `meshCubeFaceSize` texels per face side. Throws spec::Error when a mesh
// reflector is not star-shaped around its centre O.
std::vector<ReflectorSetup> defaultReflectorSetups(const scene::Scene& scene,
                                                   uint32_t meshCubeFaceSize = 256);

// A setup with a caller-chosen model, e.g. a concave bowl's inner sphere. An
// analytic model without a clip gets the one the instance's bounds imply
// (clipToBounds in reflection/solver/reflector_model.h), so an open bowl's
// missing part reflects nothing.
ReflectorSetup reflectorSetup(const scene::Scene& scene, const ReflectorSurface& surface,
                              ReflectorModel model);

// World-space bounds of an instance's vertices. Throws spec::Error for an
// out-of-range instance or mesh.
void instanceBounds(const scene::Scene& scene, uint32_t instance, glm::vec3& boundsMin,
                    glm::vec3& boundsMax);

// The cheap CPU frustum test: false when all eight corners of the box lie
// outside one clip plane of `viewProjection` (Vulkan clip space, 0 <= z <= w).
// Conservative: a box crossing a frustum corner may be reported visible.
bool boundsOnScreen(const glm::mat4& viewProjection, const glm::vec3& boundsMin,
                    const glm::vec3& boundsMax);

}  // namespace spec::reflection

#pragma once
// The reference for the stability test: every stationary point of the
// optical path |EP| + |PV| on the solver's own model of a reflector (closed
// form or cube map of r and grad r) near a direction, found by a dense search
// that does not depend on the solver's start: the local minima of |grad| on a
// grid of directions, each refined by the robust iteration.
#include <vector>

#include <glm/glm.hpp>

#include "shared/solver_types.h"

namespace spec::reflection {
struct ReflectorCubeMap;
}

namespace spec::demo {

struct StationaryPoint {
  glm::vec3 point{0.0f};  // P, world space
  // min(cos) between the mirror normal and the ways to E and V, over the
  // cosine the solver's tolerance subtends at P (its visibility slack): above
  // 1 a visible reflection beyond the solver's accuracy, below -1 an
  // invisible one, between the two on the silhouette to within that accuracy.
  float facingOverSlack = 0.0f;
  bool onReflector = true;  // not on the clipped-off part of an open reflector
};

// The stationary points for `vertex` whose directions from O lie within
// `radius` radians of the direction of `near` (world space). `cube` is
// required for a cube-map model.
std::vector<StationaryPoint> stationaryPointsNear(const gpu_shared::SolverParams& params,
                                                  const reflection::ReflectorCubeMap* cube, const glm::vec3& vertex,
                                                  const glm::vec3& near, float radius);

}  // namespace spec::demo

#pragma once
// An ellipsoid moved by an affine transform (its image is an ellipsoid), for
// reflectors described in their own space and placed by a matrix each frame.
#include <glm/glm.hpp>

#include "reflection/shape/reflector_surface.h"

namespace spec::reflection {

// The image of `ellipsoid` under `transform` (any invertible affine matrix
// that maps its axes onto orthogonal directions: rotations, translations and
// scales along them, e.g. a node's TRS with the ellipsoid's axes along the
// node's). Throws spec::Error for a singular or non-affine transform, or one
// that shears the ellipsoid's axes (the image's axes would need an eigen
// decomposition this project does not do).
Ellipsoid transformEllipsoid(const Ellipsoid& ellipsoid, const glm::mat4& transform);

// An open reflector's clip plane n . (P - origin) <= w (xyz: n, unit or zero;
// w) moved by the same kind of transform: n by the inverse transpose, the
// offset from the point origin + w n. A zero n (no clip) stays zero.
glm::vec4 transformClipPlane(const glm::vec4& clip, const glm::vec3& origin,
                             const glm::mat4& transform);

}  // namespace spec::reflection

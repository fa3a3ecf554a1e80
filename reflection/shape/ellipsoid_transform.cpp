#include "reflection/shape/ellipsoid_transform.h"

#include <cmath>

#include "engine/base/error.h"

namespace spec::reflection {

Ellipsoid transformEllipsoid(const Ellipsoid& e, const glm::mat4& m) {
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    fail("reflector transform", "not affine (its last row is not 0 0 0 1)");
  // Columns of B = L * axes * diag(radii) are the image's semi-axes.
  const glm::mat3 b = glm::mat3(m) * e.axes * glm::mat3(glm::vec3(e.radii.x, 0, 0),
                                                       glm::vec3(0, e.radii.y, 0),
                                                       glm::vec3(0, 0, e.radii.z));
  Ellipsoid out;
  out.center = glm::vec3(m * glm::vec4(e.center, 1.0f));
  for (int i = 0; i < 3; ++i) {
    out.radii[i] = glm::length(b[i]);
    if (!(out.radii[i] > 0.0f) || !std::isfinite(out.radii[i]))
      fail("reflector transform", "singular or not finite");
    out.axes[i] = b[i] / out.radii[i];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (std::abs(glm::dot(out.axes[i], out.axes[j])) > 1e-3f)  // as fitEllipsoid
        fail("reflector transform", "shears the ellipsoid's axes (not supported)");
  if (glm::determinant(out.axes) < 0.0f) out.axes[2] = -out.axes[2];  // keep a rotation
  return out;
}

glm::vec4 transformClipPlane(const glm::vec4& clip, const glm::vec3& origin,
                             const glm::mat4& transform) {
  const glm::vec3 n(clip);
  if (n == glm::vec3(0.0f)) return glm::vec4(0.0f);
  const glm::vec3 moved = glm::normalize(glm::transpose(glm::inverse(glm::mat3(transform))) * n);
  const glm::vec3 o = glm::vec3(transform * glm::vec4(origin, 1.0f));
  const glm::vec3 onPlane = glm::vec3(transform * glm::vec4(origin + clip.w * n, 1.0f));
  return glm::vec4(moved, glm::dot(moved, onPlane - o));
}

}  // namespace spec::reflection

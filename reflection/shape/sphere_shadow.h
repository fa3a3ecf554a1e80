#pragma once
// Where a convex mirror sphere shows nothing: the reflection P of a point V
// seen from the eye E must lie on the cap of the sphere E sees and on the cap
// V sees. Seen from the centre O, each cap has the angular radius
// acos(R / distance); when the angle between E and V at O exceeds the sum of
// the two, the caps are disjoint and V has no reflection (the cone of the
// eye's shadow behind the sphere lies inside this region).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace spec::reflection {

// True when no point of the ball (centre, radius ball.w) has a reflection in
// the sphere (centre, radius sphere.w) seen from `eye`, with `margin` radians
// to spare. False when the eye is inside the sphere or the ball touches it.
inline bool ballHiddenFromSphere(const glm::vec4& sphere, const glm::vec3& eye, const glm::vec4& ball,
                                 float margin = 0.0f) {
  const glm::vec3 o(sphere);
  const float radius = sphere.w;
  const glm::vec3 toEye = eye - o, toBall = glm::vec3(ball) - o;
  const float de = glm::length(toEye), db = glm::length(toBall);
  if (!(de > radius) || !(db > radius + ball.w)) return false;
  const float between = std::acos(std::clamp(glm::dot(toEye, toBall) / (de * db), -1.0f, 1.0f));
  // The cap a point of the ball sees is widest at the ball's far side; the
  // ball spans asin(rho / db) about its centre's direction.
  return between - std::asin(std::min(1.0f, ball.w / db)) >
         std::acos(radius / de) + std::acos(radius / (db + ball.w)) + margin;
}

}  // namespace spec::reflection

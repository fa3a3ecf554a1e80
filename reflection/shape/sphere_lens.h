#pragma once
// Where on a convex mirror sphere the reflections of a ball can lie, seen
// from the eye E: the reflection P of a point V lies on the cap of the sphere
// E sees (sphere_shadow.h) and on the great arc from E's direction u1 about
// the centre O to V's (the plane of incidence holds O, E and V). Along that
// arc, at angle g from u1 and b - g from V's direction (b the angle between
// them), the incidence angle at P is g + eE = (b - g) + eV, where eE and eV
// are the angles the segment OP subtends at E and at V: so
// g = (b + eV - eE) / 2 with 0 <= eE <= asin(R / |OE|) and
// 0 <= eV <= asin(R / |OV|). Over a ball (centre at angle b0 from u1,
// angular radius d = asin(rho / |OC|) about O, nearest point rho closer), g
// lies in [(b0 - d - asin(R / |OE|)) / 2, (b0 + d + asin(R / (|OC| - rho))) / 2],
// and V's direction is within the azimuth f = asin(sin d / sin b0) of the
// arc to the centre's direction, which moves P by at most f sin g. So P lies
// within that range's half-width plus f sin g of the point at the range's
// middle on the arc from u1 to the centre's direction. The largest value of
// an affine function over what is left of the eye's cap then says whether
// any reflection can lie on a plane's positive side (a screen rectangle's
// edge, say).
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>

#include <glm/glm.hpp>

namespace spec::reflection {

// Two caps of a sphere, each by its unit axis from the centre and its
// angular radius: where the reflections of a ball can lie.
struct ReflectionLens {
  glm::vec4 sphere{0.0f};  // centre, radius
  glm::vec3 eyeAxis{0.0f};
  float eyeAngle = 0.0f;
  glm::vec3 ballAxis{0.0f};
  float ballAngle = 0.0f;
};

// The lens holding every visible reflection, seen from `eye`, of every point
// of the ball (centre, radius ball.w) in the sphere (centre, radius
// sphere.w), each cap widened by `margin` radians. Nothing when the eye is
// inside the sphere, the ball touches it, or the ball's directions about the
// centre come within its angular radius of the eye's or of the opposite one
// (where the azimuth above has no bound).
inline std::optional<ReflectionLens> reflectionLensOfBall(const glm::vec4& sphere, const glm::vec3& eye,
                                                          const glm::vec4& ball, float margin = 0.0f) {
  const glm::vec3 o(sphere);
  const float radius = sphere.w;
  const glm::vec3 toEye = eye - o, toBall = glm::vec3(ball) - o;
  const float de = glm::length(toEye), db = glm::length(toBall);
  if (!(de > radius) || !(db > radius + ball.w)) return std::nullopt;
  const glm::vec3 u1 = toEye / de, u2 = toBall / db;
  const float b0 = std::acos(std::clamp(glm::dot(u1, u2), -1.0f, 1.0f));
  const float d = std::asin(std::min(1.0f, ball.w / db));
  constexpr float kPi = 3.14159265f;
  if (!(b0 > d + 1e-3f) || !(b0 + d < kPi - 1e-3f)) return std::nullopt;
  const float eyeSpan = std::asin(radius / de), ballSpan = std::asin(radius / (db - ball.w));
  const float lo = std::max(0.0f, 0.5f * (b0 - d - eyeSpan)), hi = std::min(b0 + d, 0.5f * (b0 + d + ballSpan));
  const float mid = 0.5f * (lo + hi);
  const float azimuth = std::asin(std::min(1.0f, std::sin(d) / std::sin(b0)));
  const float spread = 0.5f * (hi - lo) + azimuth * std::sin(std::min(hi, 0.5f * kPi));
  const glm::vec3 w = glm::normalize(u2 - glm::dot(u1, u2) * u1);
  return ReflectionLens{sphere, u1, std::acos(radius / de) + margin, std::cos(mid) * u1 + std::sin(mid) * w,
                        spread + margin};
}

// The largest of dot(plane.xyz, X) + plane.w over the points X of the lens;
// -infinity when its caps do not meet. It lies where the function peaks on
// the sphere, where it peaks on one cap's rim inside the other cap, or where
// the rims cross: each candidate counts when it lies in both caps (with a
// little to spare, which can only raise the answer).
inline float lensMaximum(const ReflectionLens& lens, const glm::vec4& plane) {
  const glm::vec3 o(lens.sphere), n(plane);
  const float radius = lens.sphere.w;
  const glm::vec3 u1 = lens.eyeAxis, u2 = lens.ballAxis;
  const float a1 = lens.eyeAngle, a2 = lens.ballAngle;
  const float beta = std::acos(std::clamp(glm::dot(u1, u2), -1.0f, 1.0f));
  if (beta >= a1 + a2) return -std::numeric_limits<float>::infinity();
  constexpr float kSpare = 1e-5f;
  auto inBoth = [&](const glm::vec3& x) {
    const glm::vec3 d = (x - o) / radius;
    return glm::dot(d, u1) >= std::cos(a1) - kSpare && glm::dot(d, u2) >= std::cos(a2) - kSpare;
  };
  auto value = [&](const glm::vec3& x) { return glm::dot(n, x) + plane.w; };
  float best = -std::numeric_limits<float>::infinity();
  auto consider = [&](const glm::vec3& x) {
    if (inBoth(x)) best = std::max(best, value(x));
  };
  const float length = glm::length(n);
  if (length > 0.0f) consider(o + radius * n / length);
  // On a rim (the circle of axis u, angle a), the function peaks towards n's
  // part across u.
  auto rimPeak = [&](const glm::vec3& u, float a) {
    glm::vec3 across = n - glm::dot(n, u) * u;
    if (!(glm::length(across) > 1e-6f * std::max(length, 1e-30f))) {
      // n along u: the function is the same all round the rim.
      across = glm::abs(u.x) < 0.9f ? glm::cross(u, glm::vec3(1, 0, 0)) : glm::cross(u, glm::vec3(0, 1, 0));
    }
    consider(o + radius * (std::cos(a) * u + std::sin(a) * glm::normalize(across)));
  };
  rimPeak(u1, a1);
  rimPeak(u2, a2);
  if (beta > std::abs(a1 - a2)) {
    // Angles t along the great circle from u1 through u2 (towards w): the
    // rims cross at t0, h off the circle on either side, where
    // cos a1 = cos h cos t0 and cos a2 = cos h cos(t0 - beta).
    const glm::vec3 across = u2 - glm::dot(u1, u2) * u1;
    if (!(glm::length(across) > 1e-4f)) return std::numeric_limits<float>::infinity();  // no bound here
    const glm::vec3 w = glm::normalize(across), side = glm::cross(u1, w);
    const float cos1 = std::cos(a1), cos2 = std::cos(a2);
    const float t0 = std::atan2(cos2 - cos1 * std::cos(beta), cos1 * std::sin(beta));
    const float cosH = std::clamp(cos1 / std::cos(t0), -1.0f, 1.0f);
    const float sinH = std::sqrt(std::max(0.0f, 1.0f - cosH * cosH));
    const glm::vec3 onCircle = std::cos(t0) * u1 + std::sin(t0) * w;
    for (float s : {-1.0f, 1.0f}) {
      const glm::vec3 x = o + radius * (cosH * onCircle + s * sinH * side);
      best = std::max(best, value(x));  // on both rims by construction
    }
  }
  // Rounding can leave no candidate of a lens that is nearly a point.
  return best == -std::numeric_limits<float>::infinity() ? std::numeric_limits<float>::infinity() : best;
}

}  // namespace spec::reflection

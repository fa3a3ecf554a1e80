// reflectionLensOfBall and lensMaximum (reflection/shape/sphere_lens.h)
// against the exact reflection: no visible reflection of any point of a ball
// lies beyond the largest value the lens gives for a plane, and for a ball
// beside the sphere the bound places all of its reflections on the side of
// the sphere facing it.
#include <random>

#include <gtest/gtest.h>

#include "reflection/shape/sphere_lens.h"
#include "reflection/solver/ground_truth.h"

namespace spec::reflection {
namespace {

glm::vec3 randomDirection(std::mt19937& random) {
  std::normal_distribution<float> gaussian;
  return glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
}

TEST(SphereLens, NoVisibleReflectionOfTheBallLiesBeyondTheLensMaximum) {
  const glm::vec4 sphere(0.3f, -0.2f, 0.1f, 1.3f);
  const glm::vec3 o(sphere);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> eyeDistance(1.6f, 12.0f), ballDistance(1.2f, 20.0f), ballRadius(0.01f, 2.0f),
      unit(0.0f, 1.0f), offset(-2.0f, 2.0f);
  int bounded = 0, reflections = 0;
  for (int config = 0; config < 400; ++config) {
    const glm::vec3 eye = o + eyeDistance(random) * sphere.w * randomDirection(random);
    const glm::vec4 ball(o + ballDistance(random) * sphere.w * randomDirection(random), ballRadius(random));
    const std::optional<ReflectionLens> lens = reflectionLensOfBall(sphere, eye, ball);
    if (!lens) continue;
    ++bounded;
    std::vector<glm::vec4> planes;
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 n = randomDirection(random);
      planes.emplace_back(n, -glm::dot(n, o) + offset(random) * sphere.w);
    }
    std::vector<float> maxima;
    for (const glm::vec4& plane : planes) maxima.push_back(lensMaximum(*lens, plane));
    for (int i = 0; i < 60; ++i) {
      // Points all through the ball, its surface included.
      const float r = ball.w * (i % 3 == 0 ? 1.0f : std::cbrt(unit(random)));
      const glm::vec3 v = glm::vec3(ball) + r * randomDirection(random);
      const ExactReflection exact =
          exactSphereReflection(glm::dvec3(o), double(sphere.w), glm::dvec3(eye), glm::dvec3(v));
      if (!exact.visible) continue;
      ++reflections;
      const glm::vec3 p(exact.point);
      for (size_t k = 0; k < planes.size(); ++k) {
        const float f = glm::dot(glm::vec3(planes[k]), p) + planes[k].w;
        ASSERT_LE(f, maxima[k] + 1e-4f) << config << " " << i << " " << k;
      }
    }
  }
  EXPECT_GT(bounded, 300);
  EXPECT_GT(reflections, 10000);
}

TEST(SphereLens, ABallBesideTheSphereReflectsOnTheSideFacingIt) {
  const glm::vec4 sphere(0.0f, 0.0f, 0.0f, 1.0f);
  const glm::vec3 eye(0.0f, 0.0f, 6.0f);
  const std::optional<ReflectionLens> lens = reflectionLensOfBall(sphere, eye, glm::vec4(4.0f, 0.0f, 0.0f, 0.12f));
  ASSERT_TRUE(lens.has_value());
  // Its reflections lie about the diagonal between the eye and the ball
  // (x = z = 0.7): every one has x > 0.5 (the largest of 0.5 - x is below 0)
  // and z > 0.5, and some has x > 0.65.
  EXPECT_LT(lensMaximum(*lens, glm::vec4(-1.0f, 0.0f, 0.0f, 0.5f)), 0.0f);
  EXPECT_LT(lensMaximum(*lens, glm::vec4(0.0f, 0.0f, -1.0f, 0.5f)), 0.0f);
  EXPECT_GT(lensMaximum(*lens, glm::vec4(1.0f, 0.0f, 0.0f, -0.65f)), 0.0f);
  // No bound for a ball straight behind the sphere (ballHiddenFromSphere's).
  EXPECT_FALSE(reflectionLensOfBall(sphere, eye, glm::vec4(0.0f, 0.0f, -3.0f, 0.1f)).has_value());
}

}  // namespace
}  // namespace spec::reflection

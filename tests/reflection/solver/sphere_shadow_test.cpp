// ballHiddenFromSphere (reflection/shape/sphere_shadow.h) against the exact
// reflection: whatever it calls hidden has no visible reflection, and it
// calls hidden most of what lies straight behind the sphere.
#include <random>

#include <gtest/gtest.h>

#include "reflection/shape/sphere_shadow.h"
#include "reflection/solver/ground_truth.h"

namespace spec::reflection {
namespace {

TEST(SphereShadow, WhatItHidesHasNoVisibleReflection) {
  const glm::vec3 eye(0.3f, 0.8f, 4.0f);
  const glm::vec4 sphere(0.0f, 0.0f, 0.0f, 1.0f);
  std::mt19937 random(11);
  std::normal_distribution<float> gaussian;
  std::uniform_real_distribution<float> distance(1.05f, 6.0f);
  int hidden = 0, hiddenBehind = 0, behind = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::vec3 v = distance(random) * glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
    const bool isHidden = ballHiddenFromSphere(sphere, eye, glm::vec4(v, 0.0f));
    const ExactReflection exact = exactSphereReflection(glm::dvec3(0.0), 1.0, glm::dvec3(eye), glm::dvec3(v));
    if (isHidden) {
      ++hidden;
      EXPECT_FALSE(exact.visible) << v.x << " " << v.y << " " << v.z;
    }
    // Within 10 degrees of straight behind the sphere and beyond 1.5 radii.
    if (glm::dot(glm::normalize(v), -glm::normalize(eye)) > std::cos(glm::radians(10.0f)) && glm::length(v) > 1.5f) {
      ++behind;
      hiddenBehind += isHidden;
    }
  }
  EXPECT_GT(hidden, 100);
  EXPECT_EQ(hiddenBehind, behind);
  // A ball is hidden only when all of it is: a large one there is not.
  const glm::vec3 straightBehind = -2.0f * glm::normalize(eye);
  EXPECT_TRUE(ballHiddenFromSphere(sphere, eye, glm::vec4(straightBehind, 0.2f)));
  EXPECT_FALSE(ballHiddenFromSphere(sphere, eye, glm::vec4(1.5f * straightBehind, 1.9f)));
  EXPECT_FALSE(ballHiddenFromSphere(sphere, glm::vec3(0.2f), glm::vec4(straightBehind, 0.1f)));  // eye inside
}

}  // namespace
}  // namespace spec::reflection

// The solver's early exit for vertices in the eye's shadow of a convex
// closed-form mirror (SPEC_SOLVER_SHADOW_EXIT, solver.h's inEyeShadow): it
// must change no status and no reflection, take most no_reflection vertices
// out before the first iteration, and leave mirrors it is not valid for
// (a concave one, a cube map that may be non-convex) exactly as they were.
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/reflector_model.h"

namespace spec::testing {
namespace {

const glm::vec3 kEye(0.0f, 0.5f, 6.0f);

// Half the vertices in a shell around the mirror, half behind it about the
// line from the eye through O (mostly in its shadow, some beside it).
std::vector<glm::vec4> cloud(const glm::vec3& origin, uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> gaussian;
  std::uniform_real_distribution<float> shell(1.05f, 4.0f), behind(1.2f, 5.0f), spread(-0.6f, 0.6f);
  const glm::vec3 back = glm::normalize(origin - kEye);
  const glm::vec3 side = glm::normalize(glm::cross(back, glm::vec3(0, 1, 0))), up = glm::cross(side, back);
  std::vector<glm::vec4> points;
  for (int i = 0; i < 4000; ++i) {
    glm::vec3 v;
    if (i % 2 == 0) {
      v = origin + shell(random) * glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
    } else {
      const float d = behind(random);
      v = origin + d * back + d * 0.3f * (spread(random) * side + spread(random) * up);
    }
    points.emplace_back(v, 1.0f);
  }
  return points;
}

struct Comparison {
  size_t noReflection = 0;  // without the exit
  size_t exited = 0;        // with it: no_reflection after 0 iterations where iterating took some
  uint64_t iterationsOn = 0, iterationsOff = 0;
};

// Solves with the exit and without; every status must match, and every
// vertex the exit did not take must give the same result to the bit.
Comparison compare(gpu_shared::SolverParams params, const std::vector<glm::vec4>& points,
                   const reflection::ReflectorCubeMap* cube = nullptr) {
  params.flags |= SPEC_SOLVER_SHADOW_EXIT;
  const auto on = reflection::solveOnCpu(params, points, cube);
  params.flags &= ~SPEC_SOLVER_SHADOW_EXIT;
  const auto off = reflection::solveOnCpu(params, points, cube);
  Comparison c{};
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(on[i].status, off[i].status) << "vertex " << i;
    c.iterationsOn += on[i].iterations;
    c.iterationsOff += off[i].iterations;
    c.noReflection += off[i].status == SPEC_SOLVER_NO_REFLECTION;
    const bool exited = on[i].status == SPEC_SOLVER_NO_REFLECTION && on[i].iterations == 0 && off[i].iterations > 0;
    c.exited += exited;
    if (!exited) {
      EXPECT_EQ(std::memcmp(&on[i], &off[i], sizeof(on[i])), 0) << "vertex " << i;
    }
  }
  std::printf("[ exit     ] %zu of %zu no_reflection, iterations %llu against %llu\n", c.exited, c.noReflection,
              (unsigned long long)c.iterationsOn, (unsigned long long)c.iterationsOff);
  return c;
}

TEST(ShadowExitTest, SphereShadowEndsBeforeIteratingWithEveryStatusKept) {
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  const auto params = reflection::makeSolverParams(model, reflection::SolverView{kEye, 600.0f}, {}, 1);
  EXPECT_NE(params.flags & SPEC_SOLVER_SHADOW_EXIT, 0u);  // on by default
  const Comparison c = compare(params, cloud(glm::vec3(0.0f), 3));
  ASSERT_GT(c.noReflection, 1000u);
  // On a sphere the segment test is exact up to the solver's slack: nearly
  // every no_reflection vertex leaves at once.
  EXPECT_GE(c.exited, c.noReflection * 9 / 10);
  EXPECT_LT(c.iterationsOn, c.iterationsOff * 7 / 10);
}

TEST(ShadowExitTest, OffCentreEllipsoidUsesItsInscribedBall) {
  reflection::Ellipsoid e;
  e.center = glm::vec3(0.2f, -0.1f, 0.0f);
  e.radii = glm::vec3(1.2f, 0.8f, 1.0f);
  const glm::vec3 origin(0.1f, 0.0f, 0.05f);
  const auto model = reflection::analyticReflector(e, origin);
  const auto params = reflection::makeSolverParams(model, reflection::SolverView{kEye, 600.0f}, {}, 1);
  const Comparison c = compare(params, cloud(origin, 5));
  ASSERT_GT(c.noReflection, 1000u);
  EXPECT_GT(c.exited, c.noReflection / 2);  // the ball is smaller than the shadow's body
}

TEST(ShadowExitTest, SmallImageWidensTheSlackAndStillKeepsEveryStatus) {
  // 100 pixels per radian and a 1 px tolerance: the solver's visibility
  // slack is large (about 0.07), so the exit must back off from the shadow's edge.
  const auto model = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  reflection::SolverOptions options;
  options.tolerancePx = 1.0f;
  const auto params = reflection::makeSolverParams(model, reflection::SolverView{kEye, 100.0f}, options, 1);
  const Comparison c = compare(params, cloud(glm::vec3(0.0f), 7));
  EXPECT_GT(c.exited, 0u);
  EXPECT_LT(c.exited, c.noReflection);
}

TEST(ShadowExitTest, ConcaveMirrorAndCubeMapAreNotTouched) {
  // The inside of a sphere: E and V inside, nothing is "behind" it.
  const auto inside = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f),
                                                    reflection::MirrorSide::Inside);
  std::vector<glm::vec4> interior;
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(-0.55f, 0.55f);
  for (int i = 0; i < 500; ++i) interior.emplace_back(unit(random), unit(random), unit(random), 1.0f);
  const auto concave = reflection::makeSolverParams(
      inside, reflection::SolverView{glm::vec3(-0.5f, -0.5f, 0.0f), 600.0f}, {}, 1);
  EXPECT_EQ(compare(concave, interior).exited, 0u);
  // A cube map stands for a star-shaped mesh that may be non-convex.
  const auto cube = std::make_shared<const reflection::ReflectorCubeMap>(
      reflection::buildCubeMap(reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f)), 32));
  const auto mapped = reflection::makeSolverParams(reflection::cubeMapReflector(cube),
                                                   reflection::SolverView{kEye, 600.0f}, {}, 1);
  const Comparison c = compare(mapped, cloud(glm::vec3(0.0f), 13), cube.get());
  EXPECT_GT(c.noReflection, 1000u);
  EXPECT_EQ(c.exited, 0u);
  EXPECT_EQ(c.iterationsOn, c.iterationsOff);
}

}  // namespace
}  // namespace spec::testing

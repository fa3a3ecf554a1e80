// A concave mirror (the inside of a unit sphere, E and V inside; paper 4.4).
// Zones for E = (-0.5, -0.5, 0): the bottom of the sphere is a degenerate
// reflection (a caustic) for V = (0.5, -0.5, 0), the mirror image of E;
// vertices close to the mirror are in the near zone, vertices beyond the centre
// of curvature in the far zone. Near and far converge to reflections that obey
// the law of reflection; around the caustic the solver says so (unstable, or
// not converged) instead of returning a silently wrong point.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/reflector_model.h"

namespace spec::testing {
namespace {

const glm::vec3 kEye(-0.5f, -0.5f, 0.0f);

gpu_shared::SolverParams concaveParams() {
  const auto model =
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f), reflection::MirrorSide::Inside);
  return reflection::makeSolverParams(model, reflection::SolverView{kEye, 600.0f}, reflection::SolverOptions{}, 1);
}

// Sine of the angle between the mirror normal at P and the bisector of the
// directions to E and V: zero for an exact reflection.
double lawResidual(const glm::vec3& point, const glm::vec3& vertex) {
  const glm::dvec3 p(point);
  const glm::dvec3 bisector =
      glm::normalize(glm::normalize(glm::dvec3(kEye) - p) + glm::normalize(glm::dvec3(vertex) - p));
  return glm::length(glm::cross(bisector, -glm::normalize(p)));
}

struct ZoneReport {
  size_t converged = 0, unstable = 0, notConverged = 0, other = 0;
  double worstLaw = 0.0;  // over converged and unstable results
};

ZoneReport solveZone(const glm::vec3& centre, float halfSize, uint32_t seed) {
  const gpu_shared::SolverParams params = concaveParams();
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> offset(-halfSize, halfSize);
  ZoneReport report;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 v = centre + glm::vec3(offset(random), offset(random), offset(random));
    const gpu_shared::SolverResult r = reflection::solveVertexOnCpu(params, v);
    if (r.status == SPEC_SOLVER_CONVERGED || r.status == SPEC_SOLVER_UNSTABLE) {
      (r.status == SPEC_SOLVER_CONVERGED ? report.converged : report.unstable)++;
      report.worstLaw = std::max(report.worstLaw, lawResidual(glm::vec3(r.pointLength), v));
    } else if (r.status == SPEC_SOLVER_MAX_ITERATIONS) {
      report.notConverged++;
    } else {
      report.other++;
    }
  }
  return report;
}

TEST(ConcaveReflector, TheCausticIsReportedUnstable) {
  const gpu_shared::SolverResult r = reflection::solveVertexOnCpu(concaveParams(), glm::vec3(0.5f, -0.5f, 0.0f));
  EXPECT_EQ(r.status, SPEC_SOLVER_UNSTABLE);
  EXPECT_NEAR(r.pointLength.y, -1.0f, 1e-4f);
}

TEST(ConcaveReflector, NearZoneConverges) {
  const ZoneReport z = solveZone(glm::vec3(0.4f, -0.8f, 0.0f), 0.05f, 1);
  EXPECT_EQ(z.converged, 2000u);
  EXPECT_LT(z.worstLaw, 1e-3);
}

TEST(ConcaveReflector, FarZoneConvergesToTrueReflections) {
  const ZoneReport z = solveZone(glm::vec3(0.3f, 0.45f, 0.0f), 0.15f, 2);
  EXPECT_EQ(z.other + z.notConverged, 0u);
  EXPECT_GT(z.converged, 1000u);
  EXPECT_LT(z.worstLaw, 1e-4);
}

TEST(ConcaveReflector, MiddleZoneIsFlaggedNotSilentlyWrong) {
  const ZoneReport z = solveZone(glm::vec3(0.5f, -0.5f, 0.0f), 0.02f, 3);
  // Measured: about a quarter flagged (unstable or not converged); every
  // answer given as converged or unstable is still a true reflection.
  EXPECT_GT(z.unstable + z.notConverged, 200u);
  EXPECT_GT(z.unstable, 50u);
  EXPECT_LT(z.worstLaw, 1e-3);
}

// An open bowl: the lower half (y <= 0) of the unit sphere, E above it.
const glm::vec3 kBowlEye(0.0f, 0.3f, 0.4f);

gpu_shared::SolverParams bowlParams(const glm::vec4& clip) {
  auto model =
      reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f), reflection::MirrorSide::Inside);
  model.clip = clip;
  return reflection::makeSolverParams(model, reflection::SolverView{kBowlEye, 600.0f}, reflection::SolverOptions{},
                                      1);
}

double bowlLawResidual(const glm::vec3& point, const glm::vec3& vertex) {
  const glm::dvec3 p(point);
  const glm::dvec3 bisector =
      glm::normalize(glm::normalize(glm::dvec3(kBowlEye) - p) + glm::normalize(glm::dvec3(vertex) - p));
  return glm::length(glm::cross(bisector, -glm::normalize(p)));
}

TEST(OpenReflector, ClipFollowsTheMeshBounds) {
  const reflection::Ellipsoid sphere{};  // unit sphere at the origin
  EXPECT_EQ(reflection::clipToBounds(sphere, glm::vec3(0.0f), glm::vec3(-1.0f), glm::vec3(1.0f)), glm::vec4(0.0f));
  EXPECT_EQ(reflection::clipToBounds(sphere, glm::vec3(0.0f), glm::vec3(-1.0f), glm::vec3(1.0f, 0.0f, 1.0f)),
            glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
  // Seen from an O off the centre, the offset is measured from O.
  EXPECT_EQ(reflection::clipToBounds(sphere, glm::vec3(0.0f, 0.0f, 0.25f), glm::vec3(-1.0f, -1.0f, -0.5f),
                                     glm::vec3(1.0f)),
            glm::vec4(0.0f, 0.0f, -1.0f, 0.75f));
}

TEST(OpenReflector, ABadClipIsRefused) {
  EXPECT_THROW(bowlParams(glm::vec4(0.0f, 2.0f, 0.0f, 0.0f)), Error);
  EXPECT_THROW(bowlParams(glm::vec4(0.0f, 1.0f, 0.0f, NAN)), Error);
}

TEST(OpenReflector, ReflectionsLieOnTheExistingPart) {
  const gpu_shared::SolverParams params = bowlParams(glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
  std::mt19937 random(4);
  std::uniform_real_distribution<float> offset(-0.5f, 0.5f);
  size_t converged = 0;
  double worstLaw = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 v(offset(random), -0.45f + offset(random) * 0.8f, offset(random));
    const gpu_shared::SolverResult r = reflection::solveVertexOnCpu(params, v);
    if (r.status == SPEC_SOLVER_NO_REFLECTION || r.status == SPEC_SOLVER_INSIDE) continue;
    EXPECT_LE(r.pointLength.y, 1e-3f) << "vertex " << v.x << "," << v.y << "," << v.z;
    if (r.status == SPEC_SOLVER_CONVERGED) {
      ++converged;
      worstLaw = std::max(worstLaw, bowlLawResidual(glm::vec3(r.pointLength), v));
    }
  }
  // Measured 1735 of the 1980 inside the sphere (62 unstable, 73 with every
  // stationary point on the missing half but 6); 1383 without the retries.
  EXPECT_GT(converged, 1650u);
  EXPECT_LT(worstLaw, 1e-3);
}

TEST(OpenReflector, AVertexSeenOnlyInTheMissingPartHasNoReflection) {
  // Every stationary point of E and V lies on the great circle in the plane
  // through O, E and V (here x = 0); only the cap x >= 0.5 exists.
  const gpu_shared::SolverParams params = bowlParams(glm::vec4(-1.0f, 0.0f, 0.0f, -0.5f));
  for (const glm::vec3 v : {glm::vec3(0.0f, -0.6f, -0.2f), glm::vec3(0.0f, 0.2f, -0.5f), glm::vec3(0.0f, -0.1f, 0.7f)})
    EXPECT_EQ(reflection::solveVertexOnCpu(params, v).status, SPEC_SOLVER_NO_REFLECTION);
}

}  // namespace
}  // namespace spec::testing

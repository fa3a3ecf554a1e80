#include "tests/demo/stationary_points.h"

#include "reflection/solver/shared_solver.h"

namespace spec::demo {
namespace {

constexpr int kGrid = 33;                  // directions per side of the search grid
constexpr uint32_t kRefineIterations = 60;  // the solver's own limit is 24

}  // namespace

std::vector<StationaryPoint> stationaryPointsNear(const gpu_shared::SolverParams& params,
                                                  const reflection::ReflectorCubeMap* cube, const glm::vec3& vertex,
                                                  const glm::vec3& near, float radius) {
  // The solver's frame centred on O, as solveVertexFrom sets it up.
  const glm::vec3 origin(params.origin);
  gpu_shared::SolverParams p = params;
  p.eye = glm::vec4(glm::vec3(params.eye) - origin, params.eye.w);
  p.origin = glm::vec4(glm::vec3(0.0f), params.origin.w);
  p.shape = glm::vec4(glm::vec3(params.shape) - origin, params.shape.w);
  p.kinds.w = kRefineIterations;
  const glm::vec3 v = vertex - origin;
  const glm::vec3 centre = glm::normalize(near - origin);
  const gpu_shared::TangentBasis basis = gpu_shared::tangentBasis(centre);

  std::vector<float> gradient2(kGrid * kGrid);
  std::vector<glm::vec3> directions(kGrid * kGrid);
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const float a = radius * (2.0f * float(i) / float(kGrid - 1) - 1.0f);
      const float b = radius * (2.0f * float(j) / float(kGrid - 1) - 1.0f);
      const glm::vec3 d = glm::normalize(centre + a * basis.t1 + b * basis.t2);
      const gpu_shared::PathSample s = gpu_shared::samplePath(p, v, d, cube);
      directions[i * kGrid + j] = d;
      gradient2[i * kGrid + j] = glm::dot(s.gradient, s.gradient);
    }

  std::vector<StationaryPoint> points;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      bool minimum = true;
      for (int di = -1; di <= 1 && minimum; ++di)
        for (int dj = -1; dj <= 1 && minimum; ++dj) {
          const int a = i + di, b = j + dj;
          if ((di || dj) && a >= 0 && b >= 0 && a < kGrid && b < kGrid)
            minimum = gradient2[a * kGrid + b] >= gradient2[i * kGrid + j];
        }
      if (!minimum) continue;
      const gpu_shared::SolveState refined = gpu_shared::solveRobust(p, v, directions[i * kGrid + j], 1.0f, cube);
      if (!refined.converged) continue;
      const gpu_shared::PathSample& s = refined.best;
      // The solver's visibility slack (solveAroundOrigin in shared/solver.h).
      const float slack = p.origin.w * glm::length(glm::vec3(p.eye) - s.point) / (p.eye.w * s.radius);
      points.push_back({s.point + origin, s.facing / slack, gpu_shared::clipExcess(p, s.point) <= slack * s.radius});
    }
  return points;
}

}  // namespace spec::demo

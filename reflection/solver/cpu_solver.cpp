#include "reflection/solver/cpu_solver.h"

#include "engine/base/error.h"
#include "reflection/solver/shared_solver.h"

namespace spec::reflection {

static_assert(sizeof(gpu_shared::SolverParams) == 128, "SolverParams must match its std430 layout");
static_assert(sizeof(gpu_shared::SolverResult) == 32, "SolverResult must match its std430 layout");

gpu_shared::SolverResult solveVertexOnCpu(const gpu_shared::SolverParams& params, const glm::vec3& vertex,
                                          const ReflectorCubeMap* cubeMap) {
  if (params.kinds.y == SPEC_REFLECTOR_CUBE_MAP && !cubeMap)
    fail("reflector", "cube-map evaluation without a cube map");
  return gpu_shared::solveVertex(params, vertex, cubeMap);
}

gpu_shared::SolverResult solveSecondVertexOnCpu(const gpu_shared::SolverParams& params, const glm::vec3& vertex,
                                                const gpu_shared::SolverResult& first) {
  if (params.kinds.y == SPEC_REFLECTOR_CUBE_MAP || params.kinds.z != SPEC_MIRROR_INSIDE)
    fail("reflector", "a second reflection is solved on a concave analytic mirror only");
  return gpu_shared::solveSecondVertex(params, vertex, first, nullptr);
}

void solveOnCpu(const gpu_shared::SolverParams& params, std::span<const glm::vec4> positions,
                std::span<gpu_shared::SolverResult> results, const ReflectorCubeMap* cubeMap) {
  if (params.kinds.y == SPEC_REFLECTOR_CUBE_MAP && !cubeMap)
    fail("reflector", "cube-map evaluation without a cube map");
  if (results.size() < positions.size()) fail("solver", "result storage is smaller than the vertex count");
  for (size_t i = 0; i < positions.size(); ++i)
    results[i] = gpu_shared::solveVertex(params, glm::vec3(positions[i]), cubeMap);
}

std::vector<gpu_shared::SolverResult> solveOnCpu(const gpu_shared::SolverParams& params,
                                                 std::span<const glm::vec4> positions,
                                                 const ReflectorCubeMap* cubeMap) {
  std::vector<gpu_shared::SolverResult> results(positions.size());
  solveOnCpu(params, positions, results, cubeMap);
  return results;
}

}  // namespace spec::reflection

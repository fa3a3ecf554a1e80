#pragma once
// The solver's C++ twin: the same shared code as the compute shader, for tests,
// the benchmark and hosts that want no GPU. Single-threaded and re-entrant.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "shared/solver_types.h"

namespace spec::reflection {

struct ReflectorCubeMap;

// `cubeMap` is required when params.kinds.y is SPEC_REFLECTOR_CUBE_MAP and
// ignored otherwise.
gpu_shared::SolverResult solveVertexOnCpu(const gpu_shared::SolverParams& params, const glm::vec3& vertex,
                                          const ReflectorCubeMap* cubeMap = nullptr);

// A concave analytic mirror's second reflection of `vertex` (shared/solver_second.h),
// next to `first`, solveVertexOnCpu's answer for it. Throws spec::Error for a
// cube-map reflector or a mirror seen from outside.
gpu_shared::SolverResult solveSecondVertexOnCpu(const gpu_shared::SolverParams& params, const glm::vec3& vertex,
                                                const gpu_shared::SolverResult& first);

// One result per position (xyz world space, w ignored), as the compute pass writes them.
std::vector<gpu_shared::SolverResult> solveOnCpu(const gpu_shared::SolverParams& params,
                                                 std::span<const glm::vec4> positions,
                                                 const ReflectorCubeMap* cubeMap = nullptr);

// The same into caller-owned storage (no allocation, for repeated solves);
// throws spec::Error when `results` is smaller than `positions`.
void solveOnCpu(const gpu_shared::SolverParams& params, std::span<const glm::vec4> positions,
                std::span<gpu_shared::SolverResult> results, const ReflectorCubeMap* cubeMap = nullptr);

}  // namespace spec::reflection

#pragma once
// One solve on the GPU from host data to host data: upload the positions, run
// the compute pass between two timestamps, read the results back. For the
// tests, the `specular solve` tool and the benchmark; a frame records
// recordSolve (solver_pass.h) into its own command buffer instead.
#include <span>
#include <vector>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "reflection/solver/solver_pass.h"
#include "shared/solver_types.h"

namespace spec::reflection {

struct GpuSolve {
  std::vector<gpu_shared::SolverResult> results;
  std::vector<double> gpuMilliseconds;  // per repetition, from timestamps around each dispatch
};

// Runs the solve `repetitions` times in one submission (for timing; every run
// writes the same results). params.counts.x must equal positions.size(); a cube
// map is required for SPEC_REFLECTOR_CUBE_MAP. Throws spec::Error otherwise.
// With SPEC_SOLVER_SECOND_IMAGE in params.flags, `firstResults` (one per
// position: solveVertex's answers) fill the results before the solve.
GpuSolve solveOnGpu(const gpu::Context& ctx, VkCommandPool pool, const SolverPass& pass,
                    const gpu_shared::SolverParams& params, std::span<const glm::vec4> positions,
                    const GpuReflectorCubeMap* cube = nullptr, uint32_t repetitions = 1,
                    std::span<const gpu_shared::SolverResult> firstResults = {});

}  // namespace spec::reflection

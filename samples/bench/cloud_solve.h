#pragma once
// The solver alone on the benchmark's cloud (bench_cloud.h: random vertices
// around the unit sphere), on the GPU: one dispatch in its own submission,
// timed by the wall clock around submit and wait (a timestamp pair inside one
// submission can read near zero on lavapipe, which runs compute on the
// submitting thread while its timestamps follow the rasterizer's queue).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "reflection/solver/ground_truth.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/solver_options.h"
#include "reflection/solver/solver_pass.h"
#include "samples/bench/bench_cloud.h"

namespace spec::bench {

// How the unit sphere is given to the solver.
enum class CloudReflector { Analytic, CubeMap128, CubeMap512 };
const char* cloudReflectorName(CloudReflector reflector);

struct CloudSolveStats {
  double milliseconds = 0.0;  // one solve, wall time of the waited submission
  double meanIterations = 0.0;  // over vertices with a visible exact reflection
  double p95Iterations = 0.0;
  double shareOverOnePx = 0.0;  // visible vertices not converged or more than 1 px off
};

class CloudSolver {
 public:
  // The cloud of `count` vertices and its exact reflections (computed once).
  CloudSolver(const gpu::Context& ctx, VkCommandPool pool, const reflection::SolverPass& pass,
              size_t count);
  ~CloudSolver();
  CloudSolver(const CloudSolver&) = delete;
  CloudSolver& operator=(const CloudSolver&) = delete;

  size_t count() const { return vertices_.size(); }
  // One timed solve; `accuracy` also reads the results back and scores them.
  CloudSolveStats solve(CloudReflector reflector, const reflection::SolverOptions& options,
                        bool accuracy);

 private:
  const gpu::Context& ctx_;
  VkCommandPool pool_;
  const reflection::SolverPass& pass_;
  std::vector<glm::vec4> vertices_;
  std::vector<reflection::ExactReflection> truth_;
  gpu::Buffer vertexBuffer_;
  gpu::Buffer resultBuffer_;
  reflection::ReflectorModel models_[3];
  reflection::GpuReflectorCubeMap cubes_[3];
  VkDescriptorPool descriptors_ = VK_NULL_HANDLE;
  reflection::SolverBindings bindings_[3];
};

}  // namespace spec::bench

#include "samples/bench/cloud_solve.h"

#include <chrono>
#include <memory>

#include "engine/gpu/commands.h"
#include "reflection/solver/reflector_cube_map.h"
#include "samples/bench/bench_stats.h"

namespace spec::bench {

const char* cloudReflectorName(CloudReflector reflector) {
  switch (reflector) {
    case CloudReflector::Analytic: return "analytic sphere";
    case CloudReflector::CubeMap128: return "cube map 128";
    case CloudReflector::CubeMap512: return "cube map 512";
  }
  return "unknown";
}

CloudSolver::CloudSolver(const gpu::Context& ctx, VkCommandPool pool, const reflection::SolverPass& pass,
                         size_t count)
    : ctx_(ctx), pool_(pool), pass_(pass) {
  vertices_ = sphereShell(count, 2026);
  truth_ = sphereTruth(vertices_);
  vertexBuffer_ = gpu::createBuffer(ctx, count * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                    gpu::MemoryDomain::DeviceLocal);
  resultBuffer_ = gpu::createBuffer(ctx, count * sizeof(gpu_shared::SolverResult),
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                    gpu::MemoryDomain::DeviceLocal);
  gpu::uploadToBuffer(ctx, pool, vertexBuffer_, vertices_.data(), count * sizeof(glm::vec4));
  descriptors_ = reflection::createSolverDescriptorPool(ctx.device, 3);
  // The unit sphere in closed form, and as cube maps around an off-centre O
  // (so that r varies over the texture): the same exact answers.
  models_[0] = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  const auto offCentre = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.2f, 0.1f, 0.0f));
  const uint32_t faces[3] = {0, 128, 512};
  for (int i = 0; i < 3; ++i) {
    if (i > 0) {
      auto cube = std::make_shared<reflection::ReflectorCubeMap>(reflection::buildCubeMap(offCentre, faces[i]));
      cubes_[i] = reflection::uploadReflectorCubeMap(ctx, pool, *cube);
      models_[i] = reflection::cubeMapReflector(std::move(cube));
    }
    bindings_[i] = reflection::bindSolverBuffers(ctx.device, pass, descriptors_, vertexBuffer_.buffer,
                                                 resultBuffer_.buffer, i > 0 ? &cubes_[i] : nullptr);
  }
}

CloudSolver::~CloudSolver() {
  vkDestroyDescriptorPool(ctx_.device, descriptors_, nullptr);
  for (int i = 1; i < 3; ++i) reflection::destroyReflectorCubeMap(ctx_.device, cubes_[i]);
  gpu::destroyBuffer(ctx_.device, resultBuffer_);
  gpu::destroyBuffer(ctx_.device, vertexBuffer_);
}

CloudSolveStats CloudSolver::solve(CloudReflector reflector, const reflection::SolverOptions& options,
                                   bool accuracy) {
  const int index = int(reflector);
  const gpu_shared::SolverParams params = reflection::makeSolverParams(
      models_[index], reflection::solverView(benchCamera(), kImageSize, kImageSize), options,
      uint32_t(vertices_.size()));
  CloudSolveStats stats;
  const auto start = std::chrono::steady_clock::now();
  gpu::submitAndWait(ctx_, pool_, [&](VkCommandBuffer cmd) {
    reflection::recordSolve(cmd, pass_, bindings_[index], params);
    reflection::solveResultsBarrier(cmd, resultBuffer_.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                                    VK_ACCESS_2_TRANSFER_READ_BIT);
  });
  stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!accuracy) return stats;
  std::vector<gpu_shared::SolverResult> results(vertices_.size());
  gpu::readBuffer(ctx_, pool_, resultBuffer_, results.data(), results.size() * sizeof(results[0]));
  const Accuracy a = sphereAccuracy(truth_, results);
  stats.meanIterations = a.meanIterations;
  stats.shareOverOnePx = a.shareOverOnePx;
  std::vector<double> iterations;
  for (size_t i = 0; i < results.size(); ++i)
    if (truth_[i].visible) iterations.push_back(results[i].iterations);
  stats.p95Iterations = percentile(std::move(iterations), 0.95);
  return stats;
}

}  // namespace spec::bench

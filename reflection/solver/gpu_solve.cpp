#include "reflection/solver/gpu_solve.h"

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/timestamps.h"

namespace spec::reflection {

GpuSolve solveOnGpu(const gpu::Context& ctx, VkCommandPool pool, const SolverPass& pass,
                    const gpu_shared::SolverParams& params, std::span<const glm::vec4> positions,
                    const GpuReflectorCubeMap* cube, uint32_t repetitions,
                    std::span<const gpu_shared::SolverResult> firstResults) {
  if (params.counts.x != positions.size()) fail("solver", "params.counts.x does not match the vertex count");
  const bool second = (params.flags & SPEC_SOLVER_SECOND_IMAGE) != 0;
  if (second != !firstResults.empty() || (second && firstResults.size() != positions.size()))
    fail("solver", "a second-image solve needs one first result per vertex, any other none");
  if (second && repetitions != 1) fail("solver", "a second-image solve overwrites its first results: one repetition");
  if (positions.empty()) return {};
  if (repetitions == 0) fail("solver", "at least one repetition");
  const bool needsCube = params.kinds.y == SPEC_REFLECTOR_CUBE_MAP;
  if (needsCube && !cube) fail("solver", "a cube-map reflector needs its cube map on the GPU");

  const VkDeviceSize vertexBytes = positions.size_bytes();
  const VkDeviceSize resultBytes = positions.size() * sizeof(gpu_shared::SolverResult);
  gpu::Buffer vertices = gpu::createBuffer(ctx, vertexBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           gpu::MemoryDomain::DeviceLocal);
  gpu::Buffer results = gpu::createBuffer(ctx, resultBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                          gpu::MemoryDomain::DeviceLocal);
  VkDescriptorPool descriptors = createSolverDescriptorPool(ctx.device, 1);
  gpu::TimestampQueries queries = gpu::createTimestampQueries(ctx, repetitions);
  const gpu::ScopeExit cleanup([&] {
    gpu::destroyTimestampQueries(ctx.device, queries);
    vkDestroyDescriptorPool(ctx.device, descriptors, nullptr);
    gpu::destroyBuffer(ctx.device, results);
    gpu::destroyBuffer(ctx.device, vertices);
  });

  gpu::uploadToBuffer(ctx, pool, vertices, positions.data(), vertexBytes);
  if (second) gpu::uploadToBuffer(ctx, pool, results, firstResults.data(), resultBytes);
  const SolverBindings bindings =
      bindSolverBuffers(ctx.device, pass, descriptors, vertices.buffer, results.buffer, needsCube ? cube : nullptr);
  gpu::submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    gpu::resetTimestamps(cmd, queries);
    for (uint32_t i = 0; i < repetitions; ++i) {
      // Each repetition rewrites the results the previous one wrote.
      if (i > 0)
        gpu::bufferBarrier(cmd, results.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
      const uint32_t timed = gpu::beginPass(cmd, queries, "solve");
      recordSolve(cmd, pass, bindings, params);
      gpu::endPass(cmd, queries, timed);
    }
  });
  GpuSolve solve;
  for (const gpu::PassTime& t : gpu::readTimestamps(ctx.device, queries)) solve.gpuMilliseconds.push_back(t.milliseconds);
  solve.results.resize(positions.size());
  gpu::readBuffer(ctx, pool, results, solve.results.data(), resultBytes);
  return solve;
}

}  // namespace spec::reflection

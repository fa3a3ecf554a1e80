// The reflection solver's benchmark: the CPU twin per vertex (one core) and
// the GPU dispatch (timestamps around the dispatch, and wall time of submit +
// wait) at 100k and 1M vertices, for both solvers, on the analytic sphere and
// on cube maps of 128^2 and 512^2 faces. Each row also reports the mean
// iteration count and the error against the exact reflection.
//   VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json build/bin/specular_bench
#include <chrono>
#include <ctime>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/timestamps.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/gpu_solve.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/solver_pass.h"
#include "samples/bench/bench_cloud.h"

namespace spec::bench {
namespace {

// range(1): the reflector's evaluation.
enum Reflector : int64_t { kAnalytic = 0, kCube128 = 1, kCube512 = 2 };

// The unit sphere, closed form or as a cube map around an off-centre O (so
// that r varies and the texture is not constant); same exact answers.
const reflection::ReflectorModel& model(int64_t reflector) {
  static std::map<int64_t, reflection::ReflectorModel> models;
  auto found = models.find(reflector);
  if (found != models.end()) return found->second;
  reflection::ReflectorModel m = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.0f));
  if (reflector != kAnalytic) {
    const auto offCentre = reflection::analyticReflector(reflection::Ellipsoid{}, glm::vec3(0.2f, 0.1f, 0.0f));
    m = reflection::cubeMapReflector(std::make_shared<reflection::ReflectorCubeMap>(
        reflection::buildCubeMap(offCentre, reflector == kCube128 ? 128 : 512)));
  }
  return models.emplace(reflector, std::move(m)).first->second;
}

struct Workload {
  std::vector<glm::vec4> vertices;
  std::vector<reflection::ExactReflection> truth;
};

const Workload& workload(size_t count) {
  static std::map<size_t, Workload> workloads;
  auto found = workloads.find(count);
  if (found != workloads.end()) return found->second;
  Workload w;
  w.vertices = sphereShell(count, 2026);
  w.truth = sphereTruth(w.vertices);
  return workloads.emplace(count, std::move(w)).first->second;
}

gpu_shared::SolverParams paramsFor(const benchmark::State& state, size_t count) {
  reflection::SolverOptions options;
  options.kind = state.range(0) == 0 ? reflection::SolverKind::Robust : reflection::SolverKind::Rh06;
  options.maxIterations = state.range(0) == 0 ? 24 : 32;
  return reflection::makeSolverParams(model(state.range(1)),
                                      reflection::solverView(benchCamera(), kImageSize, kImageSize), options,
                                      uint32_t(count));
}

void reportAccuracy(benchmark::State& state, const Workload& w, std::span<const gpu_shared::SolverResult> results) {
  const Accuracy a = sphereAccuracy(w.truth, results);
  state.counters["iterations"] = a.meanIterations;
  state.counters["err_mean_px"] = a.meanErrorPx;
  state.counters["err_p99_px"] = a.p99ErrorPx;
  state.counters["over_1px_pct"] = 100.0 * a.shareOverOnePx;
}

void setLabel(benchmark::State& state) {
  static const char* reflectors[] = {"analytic sphere", "cube map 128^2", "cube map 512^2"};
  state.SetLabel(std::string(state.range(0) == 0 ? "robust, " : "rh06, ") + reflectors[state.range(1)]);
}

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

void BM_CpuSolve(benchmark::State& state) {
  const Workload& w = workload(size_t(state.range(2)));
  const gpu_shared::SolverParams params = paramsFor(state, w.vertices.size());
  const reflection::ReflectorModel& m = model(state.range(1));
  std::vector<gpu_shared::SolverResult> results(w.vertices.size());  // touched once, outside the timing
  double threadSeconds = 0.0;  // this thread's CPU time: robust against other load on the machine
  for (auto _ : state) {
    const double start = threadCpuSeconds();
    reflection::solveOnCpu(params, w.vertices, results, m.cubeMap.get());
    benchmark::DoNotOptimize(results.data());
    threadSeconds += threadCpuSeconds() - start;
  }
  state.counters["cpu_ns_per_vertex"] = threadSeconds * 1e9 / (double(w.vertices.size()) * double(state.iterations()));
  reportAccuracy(state, w, results);
  setLabel(state);
}

// One device for the whole run, validation off.
struct Gpu {
  gpu::Context ctx = gpu::createContext({});
  VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
  reflection::SolverPass pass = reflection::createSolverPass(ctx);
  ~Gpu() {
    reflection::destroySolverPass(ctx.device, pass);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
  }
};

Gpu& gpuDevice() {
  static Gpu device;
  return device;
}

void BM_GpuSolve(benchmark::State& state) {
  Gpu& g = gpuDevice();
  const Workload& w = workload(size_t(state.range(2)));
  const gpu_shared::SolverParams params = paramsFor(state, w.vertices.size());
  const reflection::ReflectorModel& m = model(state.range(1));
  const VkDeviceSize resultBytes = w.vertices.size() * sizeof(gpu_shared::SolverResult);
  gpu::Buffer vertices = gpu::createBuffer(g.ctx, w.vertices.size() * sizeof(glm::vec4),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::DeviceLocal);
  gpu::Buffer results = gpu::createBuffer(g.ctx, resultBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                          gpu::MemoryDomain::DeviceLocal);
  gpu::uploadToBuffer(g.ctx, g.pool, vertices, w.vertices.data(), w.vertices.size() * sizeof(glm::vec4));
  reflection::GpuReflectorCubeMap cube;
  if (m.cubeMap) cube = reflection::uploadReflectorCubeMap(g.ctx, g.pool, *m.cubeMap);
  VkDescriptorPool descriptors = reflection::createSolverDescriptorPool(g.ctx.device, 1);
  const reflection::SolverBindings bindings = reflection::bindSolverBuffers(
      g.ctx.device, g.pass, descriptors, vertices.buffer, results.buffer, m.cubeMap ? &cube : nullptr);
  gpu::TimestampQueries queries = gpu::createTimestampQueries(g.ctx, 1);

  double wallSeconds = 0.0, gpuSeconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    gpu::submitAndWait(g.ctx, g.pool, [&](VkCommandBuffer cmd) {
      gpu::resetTimestamps(cmd, queries);
      const uint32_t pass = gpu::beginPass(cmd, queries, "solve");
      reflection::recordSolve(cmd, g.pass, bindings, params);
      gpu::endPass(cmd, queries, pass);
    });
    wallSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double seconds = gpu::readTimestamps(g.ctx.device, queries).at(0).milliseconds * 1e-3;
    gpuSeconds += seconds;
    state.SetIterationTime(seconds);
  }
  const double n = double(w.vertices.size()) * double(state.iterations());
  state.counters["gpu_ns_per_vertex"] = gpuSeconds * 1e9 / n;
  state.counters["wall_ns_per_vertex"] = wallSeconds * 1e9 / n;
  std::vector<gpu_shared::SolverResult> host(w.vertices.size());
  gpu::readBuffer(g.ctx, g.pool, results, host.data(), resultBytes);
  reportAccuracy(state, w, host);
  setLabel(state);

  gpu::destroyTimestampQueries(g.ctx.device, queries);
  vkDestroyDescriptorPool(g.ctx.device, descriptors, nullptr);
  if (m.cubeMap) reflection::destroyReflectorCubeMap(g.ctx.device, cube);
  gpu::destroyBuffer(g.ctx.device, results);
  gpu::destroyBuffer(g.ctx.device, vertices);
}

// range(0): 0 robust, 1 rh06; range(1): Reflector; range(2): vertex count.
BENCHMARK(BM_CpuSolve)
    ->ArgsProduct({{0, 1}, {kAnalytic, kCube128}, {100000}})
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_GpuSolve)
    ->ArgsProduct({{0, 1}, {kAnalytic, kCube128, kCube512}, {100000, 1000000}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace spec::bench

BENCHMARK_MAIN();

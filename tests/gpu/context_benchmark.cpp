// Cost of a Context (instance + device) with and without the validation layer:
// the fixed price every Vulkan test pays, since ctest runs each in its own process.
//   specular_gpu_context_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "engine/gpu/context.h"

namespace {

void createAndDestroy(benchmark::State& state, spec::gpu::ContextOptions options) {
  for (auto _ : state) {
    spec::gpu::Context ctx = spec::gpu::createContext(options);
    spec::gpu::destroyContext(ctx);
  }
}

BENCHMARK_CAPTURE(createAndDestroy, no_validation, spec::gpu::ContextOptions{})
    ->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(createAndDestroy, validation, spec::gpu::ContextOptions{.validation = true})
    ->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(createAndDestroy, validation_and_sync,
                  spec::gpu::ContextOptions{.validation = true, .synchronizationValidation = true})
    ->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();

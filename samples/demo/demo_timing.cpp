// build/bin/specular_demo_timing [FRAMES] [FIRST]: the exact method over the
// demo's path with and without temporal reuse (warm start and static reuse),
// the two renderers drawing the same frames in turn in one process, so that
// the machine's load falls on both alike. Prints, per configuration, the
// median frame wall time, the median GPU time of the solve (the module's first
// two timestamps) and the iterations per converged vertex, then the ratios.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "samples/demo/demo_renderer.h"

namespace {

struct Run {
  const char* name;
  bool temporal;
  std::vector<double> wall, solve;
  double iterations = 0.0;
  double converged = 0.0;
};

void record(Run& run, const spec::demo::DemoFrame& frame) {
  run.wall.push_back(frame.wallMilliseconds);
  for (const spec::gpu::PassTime& pass : frame.passTimes)
    if (pass.name == "solve") run.solve.push_back(pass.milliseconds);
  for (const spec::reflection::ReflectorSolve& solve : frame.solves)
    for (const spec::gpu_shared::SolverResult& r : solve.results)
      if (r.status == SPEC_SOLVER_CONVERGED) {
        run.iterations += r.iterations;
        run.converged += 1.0;
      }
}

// The whole of `text` as an integer in [min, max], or an error naming `name`.
uint32_t parseCount(const char* text, const char* name, uint32_t min, uint32_t max) {
  uint32_t value = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, value);
  if (ec != std::errc() || ptr != end || value < min || value > max)
    spec::fail(name, std::string("'") + text + "' is not an integer from " + std::to_string(min) + " to " +
                         std::to_string(max));
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const uint32_t frames = argc > 1 ? parseCount(argv[1], "FRAMES", 2, 10000) : 30;
    const uint32_t first = argc > 2 ? parseCount(argv[2], "FIRST", 0, 1000000) : 60;
    spec::gpu::Context ctx = spec::gpu::createContext({});
    VkCommandPool pool = spec::gpu::createCommandPool(ctx.device, ctx.queueFamily);
    Run runs[] = {{"warm start + static reuse", true, {}, {}}, {"arc start, no reuse", false, {}, {}}};
    {
      std::vector<std::unique_ptr<spec::demo::DemoRenderer>> renderers;
      for (const Run& run : runs) {
        spec::demo::DemoOptions options;
        options.width = 480;
        options.height = 270;
        options.keepSolverResults = true;
        options.warmStart = options.reuseStaticSolutions = run.temporal;
        renderers.push_back(std::make_unique<spec::demo::DemoRenderer>(&ctx, pool, options));
      }
      for (uint32_t k = first; k < first + frames; ++k)
        for (size_t i = 0; i < renderers.size(); ++i) {
          const spec::demo::DemoFrame frame = renderers[i]->render(k);
          if (k > first) record(runs[i], frame);  // the first frame has nothing to start from
        }
    }
    std::printf("exact method, 480x270, frames %u..%u, lavapipe or the first device, both in turn:\n", first + 1,
                first + frames - 1);
    for (const Run& run : runs)
      std::printf("  %-26s frame median %7.1f ms  solve (GPU) median %6.1f ms  iterations/converged vertex %.3f\n",
                  run.name, spec::demo::percentile(run.wall, 50), spec::demo::percentile(run.solve, 50),
                  run.iterations / std::max(run.converged, 1.0));
    std::printf("  ratio (temporal / none): frame %.3f, solve %.3f\n",
                spec::demo::percentile(runs[0].wall, 50) / spec::demo::percentile(runs[1].wall, 50),
                spec::demo::percentile(runs[0].solve, 50) / spec::demo::percentile(runs[1].solve, 50));
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    spec::gpu::destroyContext(ctx);
    return 0;
  } catch (const spec::Error& e) {
    std::fprintf(stderr, "specular_demo_timing: %s\n", e.what());
    return 1;
  }
}

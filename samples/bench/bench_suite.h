#pragma once
// `specular bench`: run time against error for every reflection method, taken
// in turn in one run so that ratios hold on a noisy machine. Sections:
// - frame: per variant (none, environment maps, exact, exact with a fixed
//   iteration count, rh06, the Embree reference on 1 and all threads) the
//   whole-frame wall time, each pass in its own waited submission, and the
//   image error against the reference over the reflector;
// - sweep: tolerance and maximum iterations of both solvers: solver time,
//   mean and p95 iterations and the share of vertices > 1 px from the exact
//   reflection on the cloud around the unit sphere, and the scene's image error;
// - scaling: 1k to 1M scene vertices, solver and frame time and each pass;
// - rules: every skipping rule on and off;
// - startup: creating the method and its first frame.
// Each figure is the median of `repeats` runs after one warm-up run.
#include <cstdint>
#include <functional>
#include <string>

#include "engine/gpu/context.h"
#include "engine/scene/scene.h"
#include "samples/bench/bench_results.h"

namespace spec::bench {

struct BenchOptions {
  const scene::Scene* scene = nullptr;  // the frame section's scene
  scene::Camera camera;
  std::string sceneName = "builtin";
  uint32_t width = 512;
  uint32_t height = 512;
  bool quick = false;  // fewer points, smaller clouds and scenes (a smoke run)
  int repeats = 5;
  bool rulesOnly = false;  // the rules section alone (to time a skipping rule)
  // Progress lines (one per section) go here.
  std::function<void(const std::string&)> progress;
};

// Fills results.figures (the caller sets machine and command). Throws
// spec::Error for a scene the methods refuse.
void runBenchmark(const gpu::Context& ctx, VkCommandPool pool, const BenchOptions& options,
                  Results& results);

// The device, driver and host of `ctx`.
Machine describeMachine(const gpu::Context& ctx);

}  // namespace spec::bench

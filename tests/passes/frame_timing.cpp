// Not a test: the frame time of each reflection method on the built-in scene.
//   specular_passes_timing [size=512] [runs=7] [output folder]
// Validation off; one warm-up frame per method, then `runs` frames; prints the
// median GPU time of every pass and the median wall time (prepare + record +
// submit + wait + readback) per method, then the solver's statuses and mean
// iterations on one more exact frame. With an output folder, also writes
// <method>.png and iterations.png (the figure-3c image) there. Last, the
// exact method with the paper's edges (vertices only), clipped, and clipped
// and refined (the default), frames taken in turn, with the median ratio of
// their wall times and what the edge pass did; and so one reflection per
// vertex against every reflection (severalReflections), on the built-in
// scene and on the concave bowl of passes_scenes.h.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/scene/builtin_scene.h"
#include "engine/image/png_io.h"
#include "samples/host/iteration_image.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

// Variants of the exact frame, in turn, so that all see the same machine
// load: wall time, the compaction or edge pass, the ratio to the first.
struct ExactVariant {
  const char* name;
  spec::reflection::ReflectionRenderOptions options;
};

void compareVariants(const spec::gpu::Context& ctx, VkCommandPool pool, const spec::scene::Scene& scene,
                     const spec::scene::Camera& camera, int runs, const std::vector<ExactVariant>& variants) {
  using namespace spec;
  const size_t n = variants.size();
  std::vector<reflection::ReflectionRenderer> renderers(n);
  for (size_t m = 0; m < n; ++m) {
    renderers[m] = reflection::createReflectionRenderer(ctx, pool, scene, variants[m].options);
    reflection::renderReflectionFrame(ctx, pool, renderers[m], camera);  // warm-up
  }
  std::vector<std::vector<double>> wall(n), solve(n), compact(n), reflected(n), ratios(n);
  std::vector<SpecularEdgeStats> stats(n);
  for (int run = 0; run < runs; ++run) {
    std::vector<double> frameWall(n);
    for (size_t m = 0; m < n; ++m) {
      const reflection::ReflectionFrame frame =
          reflection::renderReflectionFrame(ctx, pool, renderers[m], camera);
      frameWall[m] = frame.wallMilliseconds;
      wall[m].push_back(frame.wallMilliseconds);
      for (const gpu::PassTime& pass : frame.passTimes) {
        if (pass.name == "compact") compact[m].push_back(pass.milliseconds);
        if (pass.name == "solve") solve[m].push_back(pass.milliseconds);
        if (pass.name == "reflection passes") reflected[m].push_back(pass.milliseconds);
      }
      if (!frame.solves.empty()) stats[m] = frame.solves[0].edges;
    }
    for (size_t m = 0; m < n; ++m) ratios[m].push_back(frameWall[m] / frameWall[0]);
  }
  for (size_t m = 0; m < n; ++m) {
    std::printf("exact, %s: wall %.2f ms, solve %.2f ms, compaction or edge pass %.2f ms, back faces to composite "
                "%.2f ms, ratio to %s %.3f (median of per-run ratios)",
                variants[m].name, median(wall[m]), median(solve[m]), median(compact[m]), median(reflected[m]),
                variants[0].name, median(ratios[m]));
    if (stats[m].trianglesListed > 0)
      std::printf("; %u triangles listed, %u refined, %u clipped, %u pieces drawn",
                  stats[m].trianglesListed, stats[m].trianglesRefined, stats[m].trianglesClipped,
                  stats[m].extraTriangles);
    std::printf("\n");
  }
  for (reflection::ReflectionRenderer& r : renderers) reflection::destroyReflectionRenderer(ctx.device, r);
}

// The exact frame with the paper's edges (SPECULAR_EDGES_VERTICES), clipped,
// and clipped and refined (the default); then with one reflection per vertex
// and with every reflection (severalReflections).
void compareExactVariants(const spec::gpu::Context& ctx, VkCommandPool pool, const spec::scene::Scene& scene,
                          const spec::scene::Camera& camera, uint32_t size, int runs) {
  spec::reflection::ReflectionRenderOptions base;
  base.width = base.height = size;
  std::vector<ExactVariant> edges = {{"vertices only", base}, {"clipped", base}, {"clipped and refined", base}};
  edges[0].options.edges = SPECULAR_EDGES_VERTICES;
  edges[0].options.keepSolverResults = false;  // the edge statistics come with the results
  edges[1].options.edges = SPECULAR_EDGES_CLIP;
  compareVariants(ctx, pool, scene, camera, runs, edges);
  std::vector<ExactVariant> reflections = {{"one reflection per vertex", base}, {"every reflection", base}};
  reflections[1].options.severalReflections = true;
  compareVariants(ctx, pool, scene, camera, runs, reflections);
}

// The concave bowl of passes_scenes.h, one reflection per vertex against
// every reflection (its second images, reflection/api/second_images.h).
void compareBowl(const spec::gpu::Context& ctx, VkCommandPool pool, uint32_t size, int runs) {
  const spec::passes_test::TestScene t = spec::passes_test::bowlScene();
  spec::reflection::ReflectionRenderOptions base;
  base.width = base.height = size;
  base.reflectors = t.reflectors;
  base.keepSolverResults = false;
  std::vector<ExactVariant> reflections = {{"bowl, one reflection per vertex", base},
                                           {"bowl, every reflection", base}};
  reflections[1].options.severalReflections = true;
  compareVariants(ctx, pool, t.scene, t.camera, runs, reflections);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace spec;
  try {
    const uint32_t size = argc > 1 ? uint32_t(std::atoi(argv[1])) : 512;
    const int runs = argc > 2 ? std::atoi(argv[2]) : 7;
    const std::string output = argc > 3 ? argv[3] : "";
    if (size == 0 || runs <= 0) fail("arguments", "usage: specular_passes_timing [size] [runs]");
    gpu::Context ctx = gpu::createContext({});
    VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    const scene::Scene scene = scene::makeBuiltinScene();
    const scene::Camera camera = scene.cameras.at(0);
    size_t triangles = 0;
    for (const scene::Instance& i : scene.instances) triangles += scene.meshes[i.mesh].indices.size() / 3;
    std::printf("built-in scene: %zu instances, %zu triangles, %ux%u, %d runs (median)\n",
                scene.instances.size(), triangles, size, size, runs);
    for (reflection::ReflectionMethod method :
         {reflection::ReflectionMethod::None, reflection::ReflectionMethod::Exact,
          reflection::ReflectionMethod::EnvMap}) {
      reflection::ReflectionRenderOptions options;
      options.width = options.height = size;
      options.method = method;
      options.keepSolverResults = false;
      reflection::ReflectionRenderer renderer =
          reflection::createReflectionRenderer(ctx, pool, scene, options);
      reflection::renderReflectionFrame(ctx, pool, renderer, camera);  // warm-up
      std::map<std::string, std::vector<double>> passes;
      std::vector<std::string> order;
      std::vector<double> wall, cpu;
      for (int run = 0; run < runs; ++run) {
        const reflection::ReflectionFrame frame =
            reflection::renderReflectionFrame(ctx, pool, renderer, camera);
        for (const gpu::PassTime& pass : frame.passTimes) {
          if (!passes.count(pass.name)) order.push_back(pass.name);
          passes[pass.name].push_back(pass.milliseconds);
        }
        wall.push_back(frame.wallMilliseconds);
        cpu.push_back(frame.cpuMilliseconds);
      }
      std::printf("%-7s wall %7.2f ms (CPU before recording %.2f ms);",
                  reflection::reflectionMethodName(method), median(wall), median(cpu));
      for (const std::string& name : order)
        std::printf(" %s %.2f", name.c_str(), median(passes[name]));
      std::printf("  [GPU ms]\n");
      if (!output.empty())
        image::writePng(output + "/" + reflection::reflectionMethodName(method) + ".png",
                        reflection::renderReflectionFrame(ctx, pool, renderer, camera).image);
      reflection::destroyReflectionRenderer(ctx.device, renderer);
    }
    // The solver's answers on one exact frame (results copied back).
    reflection::ReflectionRenderOptions options;
    options.width = options.height = size;
    reflection::ReflectionRenderer renderer =
        reflection::createReflectionRenderer(ctx, pool, scene, options);
    const reflection::ReflectionFrame frame =
        reflection::renderReflectionFrame(ctx, pool, renderer, camera);
    for (const reflection::ReflectorSolve& solve : frame.solves) {
      uint32_t statuses[SPEC_SOLVER_STATUS_COUNT] = {};
      double iterations = 0.0;
      for (const spec::gpu_shared::SolverResult& r : solve.results) {
        ++statuses[std::min<uint32_t>(r.status, SPEC_SOLVER_STATUS_COUNT - 1)];
        iterations += r.iterations;
      }
      std::printf("reflector %u: %zu vertices, converged %u, max iterations %u, no reflection %u, "
                  "inside %u, invalid %u, unstable %u; mean iterations %.2f\n",
                  solve.instance, solve.results.size(), statuses[0], statuses[1], statuses[2],
                  statuses[3], statuses[4], statuses[5],
                  solve.results.empty() ? 0.0 : iterations / double(solve.results.size()));
      if (!output.empty() && !solve.results.empty()) {
        image::ImageRGBA dimmed = frame.image;
        for (glm::vec4& p : dimmed.pixels) p = glm::vec4(glm::vec3(p) * 0.15f, 1.0f);
        image::writePng(output + "/iterations.png",
                        reflection::iterationImage(camera, size, size, solve.results,
                                                   options.solver.maxIterations, dimmed,
                                                   &frame.reflectorMask));
      }
    }
    reflection::destroyReflectionRenderer(ctx.device, renderer);
    compareExactVariants(ctx, pool, scene, camera, size, runs);
    compareBowl(ctx, pool, size, runs);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specular_passes_timing: %s\n", e.what());
    return 1;
  }
}

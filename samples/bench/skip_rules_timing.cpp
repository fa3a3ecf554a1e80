// Not a test: SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT and
// SPECULAR_SKIP_DISTANT_BY_ENVMAP on and off on the scaling scenes where they
// have work to skip, and the goal there (exact / none).
//   specular_skip_rules_timing [vertices=100000] [rounds=7] [size=512] [edges=refine|vertices]
// (at a million vertices the edge pass's slots exceed lavapipe's 128 MiB
// storage-buffer range: `vertices` there, the paper's edges)
// Validation off. Per layout (reflections off screen, distant objects, all
// around the mirror): none, exact, and exact with each rule off, each with a
// warm-up frame, then `rounds` rounds taking them in turn (the
// one-submission frame, then the split one, samples/bench/split_frame.h).
// Prints the medians of the frame's wall time and of the module's solve and
// reflected-scene passes, their ratios, and the picture's difference with
// each rule on and off.
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/image/compare.h"
#include "samples/bench/bench_scenes.h"
#include "samples/bench/bench_stats.h"
#include "samples/bench/split_frame.h"
#include "samples/host/reflection_frame.h"

namespace {

using namespace spec;

struct Variant {
  const char* name;
  reflection::ReflectionRenderOptions options;
  reflection::ReflectionRenderer renderer;
  reflection::ReflectionFrame first;
  std::map<std::string, std::vector<double>> samples;
  double median(const char* key) { return bench::median(samples[key]); }
};

struct Rule {
  const char* name;
  uint32_t bit;
};
constexpr Rule kRules[] = {{"outside reflector rect", SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT},
                           {"distant by environment map", SPECULAR_SKIP_DISTANT_BY_ENVMAP}};

void measureLayout(const gpu::Context& ctx, VkCommandPool pool, bench::CloudLayout layout, uint64_t vertices,
                   int rounds, uint32_t size, SpecularEdges edges) {
  const scene::Scene scene = bench::makeScalingScene(vertices, layout);
  const scene::Camera& camera = scene.cameras.at(0);
  std::vector<Variant> variants(2 + std::size(kRules));
  variants[0].name = "none";
  variants[1].name = "exact";
  for (Variant& v : variants) {
    v.options.width = v.options.height = size;
    v.options.keepSolverResults = false;
    v.options.edges = edges;
  }
  variants[0].options.method = reflection::ReflectionMethod::None;
  for (size_t k = 0; k < std::size(kRules); ++k) {
    variants[2 + k].name = kRules[k].name;
    variants[2 + k].options.disabledSkipRules = kRules[k].bit;
  }
  for (Variant& v : variants) {
    v.renderer = reflection::createReflectionRenderer(ctx, pool, scene, v.options);
    v.first = reflection::renderReflectionFrame(ctx, pool, v.renderer, camera);
  }
  for (int round = 0; round < rounds; ++round) {
    for (Variant& v : variants) {
      v.samples["frame"].push_back(reflection::renderReflectionFrame(ctx, pool, v.renderer, camera).wallMilliseconds);
      for (const bench::PassWall& pass : bench::timeSplitFrame(ctx, pool, v.renderer, camera))
        v.samples[pass.name].push_back(pass.milliseconds);
    }
  }
  for (Variant& v : variants) reflection::destroyReflectionRenderer(ctx.device, v.renderer);
  Variant& none = variants[0];
  Variant& exact = variants[1];
  std::printf("%s %llu: frame none %.1f ms, exact %.1f ms (exact / none %.3f); exact's passes: forward %.1f, solve "
              "%.1f, compact %.1f, back faces %.1f, reflected scene %.1f, composite %.1f, readback %.1f ms\n",
              bench::cloudLayoutName(layout), (unsigned long long)vertices, none.median("frame"),
              exact.median("frame"), exact.median("frame") / none.median("frame"), exact.median("forward"),
              exact.median("module solve"), exact.median("module compact"), exact.median("module back faces"),
              exact.median("module reflected scene"), exact.median("module composite"), exact.median("readback"));
  for (size_t k = 0; k < std::size(kRules); ++k) {
    Variant& off = variants[2 + k];
    const image::CompareResult diff = image::compareImages(exact.first.image, off.first.image);
    std::printf("  %s off: frame %.1f ms (/ none %.3f), saving %.3f | solve %.1f ms, saving %.3f | reflected scene "
                "%.1f ms, saving %.3f | on vs off: mean %.2g, max %.3g, %llu px over 2/255\n",
                kRules[k].name, off.median("frame"), off.median("frame") / none.median("frame"),
                1.0 - exact.median("frame") / off.median("frame"), off.median("module solve"),
                1.0 - exact.median("module solve") / off.median("module solve"), off.median("module reflected scene"),
                1.0 - exact.median("module reflected scene") / off.median("module reflected scene"),
                diff.meanAbsError, diff.maxError, (unsigned long long)diff.pixelsOverThreshold);
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const long long vertices = argc > 1 ? std::atoll(argv[1]) : 100000;
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
    const long long size = argc > 3 ? std::atoll(argv[3]) : 512;
    const std::string edgesName = argc > 4 ? argv[4] : "refine";
    if (vertices < 1 || vertices > 4000000 || rounds < 1 || rounds > 1000 || size < 1 || size > 8192 ||
        (edgesName != "refine" && edgesName != "vertices"))
      fail("arguments", "usage: specular_skip_rules_timing [vertices 1..4000000] [rounds 1..1000] [size 1..8192] "
                        "[edges refine|vertices]");
    const SpecularEdges edges = edgesName == "refine" ? SPECULAR_EDGES_CLIP_AND_REFINE : SPECULAR_EDGES_VERTICES;
    gpu::Context ctx = gpu::createContext({});
    VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    for (bench::CloudLayout layout :
         {bench::CloudLayout::OffScreenReflections, bench::CloudLayout::Distant, bench::CloudLayout::Around})
      measureLayout(ctx, pool, layout, uint64_t(vertices), rounds, uint32_t(size), edges);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "specular_skip_rules_timing: %s\n", error.what());
    return 1;
  }
  return 0;
}

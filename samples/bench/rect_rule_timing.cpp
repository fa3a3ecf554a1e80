// Not a test: SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT on the scaling scenes where
// it has work to skip, and the goal there (exact / none).
//   specular_rect_rule_timing [vertices=100000] [rounds=7] [size=512]
// Validation off. Per layout (reflections off screen, distant objects, all
// around the mirror): none, exact, and exact with the rule off, each with a
// warm-up frame, then `rounds` rounds taking the three in turn (the
// one-submission frame, then the split one, samples/bench/split_frame.h).
// Prints the medians of the frame's wall time and of the module's reflected
// scene pass, their ratios, and the picture's difference with the rule on and off.
#include <cstdio>
#include <cstdlib>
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
};

void measureLayout(const gpu::Context& ctx, VkCommandPool pool, bench::CloudLayout layout, uint64_t vertices,
                   int rounds, uint32_t size) {
  const scene::Scene scene = bench::makeScalingScene(vertices, layout);
  const scene::Camera& camera = scene.cameras.at(0);
  std::vector<Variant> variants(3);
  variants[0].name = "none";
  variants[1].name = "exact";
  variants[2].name = "exact, rule off";
  for (Variant& v : variants) {
    v.options.width = v.options.height = size;
    v.options.keepSolverResults = false;
  }
  variants[0].options.method = reflection::ReflectionMethod::None;
  variants[2].options.disabledSkipRules = SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT;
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
  auto at = [&](int i, const char* key) { return bench::median(variants[size_t(i)].samples[key]); };
  const image::CompareResult diff = image::compareImages(variants[1].first.image, variants[2].first.image);
  std::printf("%s %llu: frame none %.1f exact %.1f rule off %.1f ms | exact/none %.3f, rule off/none %.3f, "
              "frame saving %.3f | reflected scene %.1f against %.1f ms, saving %.3f | on vs off: mean %.2g, "
              "max %.3g, %llu px over 2/255\n",
              bench::cloudLayoutName(layout), (unsigned long long)vertices, at(0, "frame"), at(1, "frame"),
              at(2, "frame"), at(1, "frame") / at(0, "frame"), at(2, "frame") / at(0, "frame"),
              1.0 - at(1, "frame") / at(2, "frame"), at(1, "module reflected scene"),
              at(2, "module reflected scene"), 1.0 - at(1, "module reflected scene") / at(2, "module reflected scene"),
              diff.meanAbsError, diff.maxError, (unsigned long long)diff.pixelsOverThreshold);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const long long vertices = argc > 1 ? std::atoll(argv[1]) : 100000;
    const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
    const long long size = argc > 3 ? std::atoll(argv[3]) : 512;
    if (vertices < 1 || vertices > 4000000 || rounds < 1 || rounds > 1000 || size < 1 || size > 8192)
      fail("arguments", "usage: specular_rect_rule_timing [vertices 1..4000000] [rounds 1..1000] [size 1..8192]");
    gpu::Context ctx = gpu::createContext({});
    VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    for (bench::CloudLayout layout :
         {bench::CloudLayout::OffScreenReflections, bench::CloudLayout::Distant, bench::CloudLayout::Around})
      measureLayout(ctx, pool, layout, uint64_t(vertices), rounds, uint32_t(size));
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "specular_rect_rule_timing: %s\n", error.what());
    return 1;
  }
  return 0;
}

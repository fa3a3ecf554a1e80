// Not a test: SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT and
// SPECULAR_SKIP_DISTANT_BY_ENVMAP on and off on the scaling scenes where they
// have work to skip, and the goal there (exact / none); then
// SPECULAR_SKIP_PATCH_UNREACHABLE on and off on the built-in scene with every
// reflection (its teapot split into patches), against one reflection per
// vertex.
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
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/image/compare.h"
#include "engine/scene/builtin_scene.h"
#include "samples/bench/bench_scenes.h"
#include "samples/bench/split_frame.h"
#include "samples/host/reflection_frame.h"

namespace {

using namespace spec;
using bench::medianOf;

struct Rule {
  const char* name;
  uint32_t bit;
};
constexpr Rule kRules[] = {{"outside reflector rect", SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT},
                           {"distant by environment map", SPECULAR_SKIP_DISTANT_BY_ENVMAP}};

// `count` variants rendering size x size with `edges`, no results kept.
std::vector<bench::GpuVariant> variantsOf(size_t count, uint32_t size, SpecularEdges edges) {
  std::vector<bench::GpuVariant> variants(count);
  for (bench::GpuVariant& v : variants) {
    v.options.width = v.options.height = size;
    v.options.keepSolverResults = false;
    v.options.edges = edges;
  }
  return variants;
}

void measureLayout(const gpu::Context& ctx, VkCommandPool pool, bench::CloudLayout layout, uint64_t vertices,
                   int rounds, uint32_t size, SpecularEdges edges) {
  const scene::Scene scene = bench::makeScalingScene(vertices, layout);
  const scene::Camera& camera = scene.cameras.at(0);
  std::vector<bench::GpuVariant> variants = variantsOf(2 + std::size(kRules), size, edges);
  variants[0].name = "none";
  variants[1].name = "exact";
  variants[0].options.method = reflection::ReflectionMethod::None;
  for (size_t k = 0; k < std::size(kRules); ++k) {
    variants[2 + k].name = kRules[k].name;
    variants[2 + k].options.disabledSkipRules = kRules[k].bit;
  }
  bench::measureVariants(ctx, pool, scene, camera, rounds, variants);
  const bench::GpuVariant& none = variants[0];
  const bench::GpuVariant& exact = variants[1];
  std::printf("%s %llu: frame none %.1f ms, exact %.1f ms (exact / none %.3f); exact's passes: forward %.1f, solve "
              "%.1f, compact %.1f, back faces %.1f, reflected scene %.1f, composite %.1f, readback %.1f ms\n",
              bench::cloudLayoutName(layout), (unsigned long long)vertices, medianOf(none, "wall"),
              medianOf(exact, "wall"), medianOf(exact, "wall") / medianOf(none, "wall"),
              medianOf(exact, "pass forward"), medianOf(exact, "pass module solve"),
              medianOf(exact, "pass module compact"), medianOf(exact, "pass module back faces"),
              medianOf(exact, "pass module reflected scene"), medianOf(exact, "pass module composite"),
              medianOf(exact, "pass readback"));
  for (size_t k = 0; k < std::size(kRules); ++k) {
    const bench::GpuVariant& off = variants[2 + k];
    const image::CompareResult diff = image::compareImages(exact.first.image, off.first.image);
    std::printf("  %s off: frame %.1f ms (/ none %.3f), saving %.3f | solve %.1f ms, saving %.3f | reflected scene "
                "%.1f ms, saving %.3f | on vs off: mean %.2g, max %.3g, %llu px over 2/255\n",
                kRules[k].name, medianOf(off, "wall"), medianOf(off, "wall") / medianOf(none, "wall"),
                1.0 - medianOf(exact, "wall") / medianOf(off, "wall"), medianOf(off, "pass module solve"),
                1.0 - medianOf(exact, "pass module solve") / medianOf(off, "pass module solve"),
                medianOf(off, "pass module reflected scene"),
                1.0 - medianOf(exact, "pass module reflected scene") / medianOf(off, "pass module reflected scene"),
                diff.meanAbsError, diff.maxError, (unsigned long long)diff.pixelsOverThreshold);
  }
  std::fflush(stdout);
}

// The built-in scene's teapot with every reflection (severalReflections),
// SPECULAR_SKIP_PATCH_UNREACHABLE on and off, against one reflection per vertex.
void measurePatches(const gpu::Context& ctx, VkCommandPool pool, int rounds, uint32_t size, SpecularEdges edges) {
  const scene::Scene scene = scene::makeBuiltinScene();
  std::vector<bench::GpuVariant> variants = variantsOf(3, size, edges);
  variants[0].name = "one reflection";
  variants[1].name = "every reflection";
  variants[2].name = "every reflection, patch unreachable off";
  variants[1].options.severalReflections = variants[2].options.severalReflections = true;
  variants[2].options.disabledSkipRules = SPECULAR_SKIP_PATCH_UNREACHABLE;
  bench::measureVariants(ctx, pool, scene, scene.cameras.at(0), rounds, variants);
  const bench::GpuVariant& one = variants[0];
  for (size_t k = 1; k < variants.size(); ++k) {
    const bench::GpuVariant& v = variants[k];
    std::printf("built-in scene, %s: frame %.1f ms (/ one reflection %.3f), solve %.1f, compact %.1f, reflected scene "
                "%.1f ms\n",
                v.name.c_str(), medianOf(v, "wall"), medianOf(v, "wall") / medianOf(one, "wall"),
                medianOf(v, "pass module solve"), medianOf(v, "pass module compact"),
                medianOf(v, "pass module reflected scene"));
  }
  const image::CompareResult diff = image::compareImages(variants[1].first.image, variants[2].first.image);
  std::printf("  patch unreachable off: frame saving %.3f, solve saving %.3f | on vs off: mean %.2g, max %.3g, %llu px "
              "over 2/255\n",
              1.0 - medianOf(variants[1], "wall") / medianOf(variants[2], "wall"),
              1.0 - medianOf(variants[1], "pass module solve") / medianOf(variants[2], "pass module solve"),
              diff.meanAbsError, diff.maxError, (unsigned long long)diff.pixelsOverThreshold);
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
    measurePatches(ctx, pool, rounds, uint32_t(size), edges);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "specular_skip_rules_timing: %s\n", error.what());
    return 1;
  }
  return 0;
}

// Not a test: the images of the edge-pass figures, for measuring them with an
// outside metric (FLIP, say).
//   specular_passes_images OUTPUT_FOLDER [size=512]
// For the coarse-contact and bowl scenes of passes_scenes.h writes, as
// <scene>.<variant>.png with <scene>.<variant>.mask.png (the reflector's
// pixels): the Embree reference, the exact method with the paper's edges
// (vertices), clipped (clip), clipped and refined (refine) and that with
// every reflection (all: severalReflections), and the environment map,
// infinite (envmap) and box-projected (parallax).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/image/png_io.h"
#include "reflection/reference/reference_renderer.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"

namespace {

using namespace spec;

void write(const std::string& prefix, const image::ImageRGBA& picture, const image::Mask& mask) {
  image::writePng(prefix + ".png", picture);
  image::writeMaskPng(prefix + ".mask.png", mask);
}

void renderScene(const gpu::Context& ctx, VkCommandPool pool, const passes_test::TestScene& t,
                 uint32_t size, const std::string& folder) {
  const std::string prefix = folder + "/" + t.name + ".";
  reference::ReferenceOptions referenceOptions;
  referenceOptions.width = referenceOptions.height = size;
  referenceOptions.progress = false;
  referenceOptions.instanceIds = true;
  const reference::ReferenceResult expected = reference::renderReference(t.scene, t.camera, referenceOptions);
  write(prefix + "embree", expected.image,
        reflection::reflectorMask(t.scene, expected.instanceIds, size, size));
  struct Variant {
    const char* name;
    reflection::ReflectionMethod method;
    SpecularEdges edges;
    bool parallax;
    bool severalReflections;
  };
  const Variant variants[] = {
      {"vertices", reflection::ReflectionMethod::Exact, SPECULAR_EDGES_VERTICES, false, false},
      {"clip", reflection::ReflectionMethod::Exact, SPECULAR_EDGES_CLIP, false, false},
      {"refine", reflection::ReflectionMethod::Exact, SPECULAR_EDGES_CLIP_AND_REFINE, false, false},
      {"all", reflection::ReflectionMethod::Exact, SPECULAR_EDGES_CLIP_AND_REFINE, false, true},
      {"envmap", reflection::ReflectionMethod::EnvMap, SPECULAR_EDGES_CLIP_AND_REFINE, false, false},
      {"parallax", reflection::ReflectionMethod::EnvMap, SPECULAR_EDGES_CLIP_AND_REFINE, true, false}};
  for (const Variant& v : variants) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = size;
    options.reflectors = t.reflectors;
    options.method = v.method;
    options.edges = v.edges;
    options.envMap.parallaxCorrected = v.parallax;
    options.severalReflections = v.severalReflections;
    const reflection::ReflectionFrame frame =
        reflection::renderWithReflections(ctx, pool, t.scene, t.camera, options);
    write(prefix + v.name, frame.image, frame.reflectorMask);
    for (const reflection::ReflectorSolve& solve : frame.solves)
      if (solve.edges.trianglesListed > 0)
        std::printf("%s %s: edge pass %u triangles listed, %u refined, %u clipped, %u pieces\n",
                    t.name.c_str(), v.name, solve.edges.trianglesListed, solve.edges.trianglesRefined,
                    solve.edges.trianglesClipped, solve.edges.extraTriangles);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) fail("arguments", "usage: specular_passes_images OUTPUT_FOLDER [size]");
    const std::string folder = argv[1];
    const uint32_t size = argc > 2 ? uint32_t(std::atoi(argv[2])) : 512;
    if (size == 0 || size > 4096) fail("size", "must be 1..4096");
    gpu::Context ctx = gpu::createContext({});
    VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    renderScene(ctx, pool, passes_test::coarseContactScene(), size, folder);
    renderScene(ctx, pool, passes_test::bowlScene(), size, folder);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specular_passes_images: %s\n", e.what());
    return 1;
  }
}

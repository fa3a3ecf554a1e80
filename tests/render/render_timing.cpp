// Measures the renderer's GPU time per pass (timestamp queries) on the
// built-in scene plus a finely tessellated sphere on the floor (about 100k
// triangles in all): `specular_render_timing [size] [frames] [shadow resolution]
// [filter radius] [image.png|image.exr]` (defaults 512, 10, 1024, 1, none). Prints the scene's size and, per pass, the median
// and minimum over the frames after one warm-up frame. The shadow maps are
// redrawn every frame here, so their cost shows (the renderer draws them once
// by default). Validation is off: this is a measurement, not a test.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/image/png_io.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_stats.h"

namespace {

uint32_t argument(int argc, char** argv, int index, uint32_t fallback) {
  if (argc <= index) return fallback;
  const long value = std::strtol(argv[index], nullptr, 10);
  if (value <= 0 || value > 16384) spec::fail(argv[index], "expected a positive count up to 16384");
  return uint32_t(value);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const uint32_t size = argument(argc, argv, 1, 512);
    const uint32_t frames = argument(argc, argv, 2, 10);
    spec::render::RendererOptions options;
    options.shadows.resolution = argument(argc, argv, 3, 1024);
    options.redrawShadowsEveryFrame = true;  // time the shadow pass in every frame
    if (argc > 4) options.shadows.filterRadius = uint32_t(std::strtoul(argv[4], nullptr, 10));

    spec::scene::Scene scene = spec::scene::makeBuiltinScene();
    // 2 * 128 * 139 = 35,584 more triangles, in view of the default camera.
    scene.meshes.push_back(spec::scene::makeUvSphere(0.25f, 128, 140));
    spec::scene::Instance sphere;
    sphere.name = "timing sphere";
    sphere.mesh = uint32_t(scene.meshes.size() - 1);
    sphere.material = 0;
    sphere.transform[3] = glm::vec4(-0.6f, 0.25f, -0.6f, 1.0f);
    scene.instances.push_back(sphere);
    const spec::scene::SceneStats stats = spec::scene::computeStats(scene);
    spec::gpu::Context ctx = spec::gpu::createContext({});
    VkCommandPool pool = spec::gpu::createCommandPool(ctx.device, ctx.queueFamily);
    spec::render::GpuScene gpuScene = spec::render::uploadScene(ctx, pool, scene);
    spec::render::Renderer renderer =
        spec::render::createRenderer(ctx, pool, gpuScene, size, size, options);
    std::printf("scene: %llu triangles, %llu instances, %llu lights, %zu shadow layers of %u^2\n",
                (unsigned long long)stats.triangles, (unsigned long long)stats.instances,
                (unsigned long long)stats.lights, renderer.shadowPass.plan.layers.size(),
                options.shadows.resolution);

    spec::render::RenderedFrame last;
    std::map<std::string, std::vector<double>> times;
    std::vector<std::string> order;
    for (uint32_t frame = 0; frame <= frames; ++frame) {
      last = spec::render::renderToImage(ctx, pool, renderer, scene.cameras.at(0));
      if (frame == 0) continue;  // warm-up: first-use costs
      for (const spec::gpu::PassTime& pass : last.passTimes) {
        if (times.find(pass.name) == times.end()) order.push_back(pass.name);
        times[pass.name].push_back(pass.milliseconds);
      }
    }
    std::printf("%ux%u, %u frames, GPU ms per pass (median / min):\n", size, size, frames);
    for (const std::string& name : order) {
      std::vector<double>& t = times[name];
      std::sort(t.begin(), t.end());
      std::printf("  %-9s %8.2f / %8.2f\n", name.c_str(), t[t.size() / 2], t.front());
    }
    if (argc > 5) spec::image::writeImage(argv[5], last.image);
    spec::render::destroyRenderer(ctx.device, renderer);
    spec::render::destroyGpuScene(ctx.device, gpuScene);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    spec::gpu::destroyContext(ctx);
  } catch (const spec::Error& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 1;
  }
  return 0;
}

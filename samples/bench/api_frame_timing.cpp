// Not a test: the exact method's frame time through the public API
// (include/specular/reflections.h) with engine/render as the host, on the
// built-in scene, with one and two frames in flight, the objects standing
// still or moving every frame.
//   specular_api_timing [size=512] [frames=21]
// Validation off. Per configuration: one warm-up frame per slot, then
// `frames` frames round-robin over the slots (each slot's fence waited for
// before it is reused, as a host does). Prints the median GPU time of the
// module's work (its SPECULAR_TIMESTAMP_COUNT timestamps: solve, compaction,
// reflection passes) and the wall time per frame over the whole run (with two
// slots the CPU records one frame while the GPU runs the other).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "samples/host/render_host.h"

namespace {

using namespace spec;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

struct Slot {
  render::Renderer renderer;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  VkQueryPool queries = VK_NULL_HANDLE;
  bool pending = false;
};

struct Result {
  double moduleGpuMs = 0.0;
  double wallMsPerFrame = 0.0;
};

Result run(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
           const render::GpuScene& gpuScene, uint32_t size, uint32_t slots, bool moving,
           int frames) {
  std::vector<Slot> ring(slots);
  for (Slot& s : ring) {
    s.renderer = render::createRenderer(ctx, pool, gpuScene, size, size);
    s.pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    s.cmd = gpu::allocateCommandBuffer(ctx.device, s.pool);
    s.fence = gpu::createFence(ctx.device);
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = SPECULAR_TIMESTAMP_COUNT;
    VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &s.queries));
  }
  host::RenderHostOptions options;
  options.framesInFlight = slots;
  host::RenderHost host = host::createRenderHost(ctx, pool, ring[0].renderer, scene, options);
  const scene::Camera camera = scene.cameras.at(0);
  std::vector<glm::mat4> rest(scene.instances.size());
  for (size_t i = 0; i < rest.size(); ++i) rest[i] = scene.instances[i].transform;

  std::vector<double> gpuMs;
  const double period = ctx.properties.limits.timestampPeriod * 1e-6;
  const auto collect = [&](Slot& s, bool keep) {
    if (!s.pending) return;
    gpu::waitForFence(ctx.device, s.fence);
    s.pending = false;
    uint64_t ticks[SPECULAR_TIMESTAMP_COUNT];
    VK_CHECK(vkGetQueryPoolResults(ctx.device, s.queries, 0, SPECULAR_TIMESTAMP_COUNT, sizeof(ticks),
                                   ticks, sizeof(uint64_t), VK_QUERY_RESULT_64_BIT));
    if (keep) gpuMs.push_back(double(ticks[SPECULAR_TIMESTAMP_COUNT - 1] - ticks[0]) * period);
  };
  std::chrono::steady_clock::time_point start;
  const int total = int(slots) + frames;  // the first frame of each slot warms up
  for (int f = 0; f < total; ++f) {
    if (f == int(slots)) {
      for (Slot& s : ring) collect(s, false);
      start = std::chrono::steady_clock::now();
    }
    Slot& s = ring[f % slots];
    collect(s, f >= int(slots) + int(slots));
    if (moving) {
      // Every object except the reflectors slides and turns a little.
      const float t = 0.05f * float(f);
      for (size_t i = 0; i < rest.size(); ++i) {
        if (scene.instances[i].reflector) continue;
        const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.05f * std::sin(t), 0, 0)) *
                            rest[i] * glm::rotate(glm::mat4(1.0f), 0.1f * std::sin(t), glm::vec3(0, 1, 0));
        host::storeMatrix(m, host.instances[i].objectToWorld);
      }
    }
    VK_CHECK(vkResetCommandPool(ctx.device, s.pool, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(s.cmd, &begin));
    vkCmdResetQueryPool(s.cmd, s.queries, 0, SPECULAR_TIMESTAMP_COUNT);
    const uint32_t slot = uint32_t(f % slots);
    const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
      host::recordRenderHost(cmd, host, s.renderer, camera, targets, slot, s.queries, 0);
    };
    render::recordFrame(s.cmd, s.renderer, camera, {&hook, 1});
    VK_CHECK(vkEndCommandBuffer(s.cmd));
    VK_CHECK(vkResetFences(ctx.device, 1, &s.fence));
    gpu::submit(ctx.queue, s.cmd, s.fence);
    s.pending = true;
  }
  for (Slot& s : ring) collect(s, true);
  const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  host::destroyRenderHost(host);
  for (Slot& s : ring) {
    vkDestroyQueryPool(ctx.device, s.queries, nullptr);
    vkDestroyFence(ctx.device, s.fence, nullptr);
    vkDestroyCommandPool(ctx.device, s.pool, nullptr);
    render::destroyRenderer(ctx.device, s.renderer);
  }
  return {median(gpuMs), wall / frames};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const uint32_t size = argc > 1 ? uint32_t(std::atoi(argv[1])) : 512;
    const int frames = argc > 2 ? std::atoi(argv[2]) : 21;
    if (size == 0 || size > 8192 || frames <= 0 || frames > 100000)
      fail("arguments", "usage: specular_api_timing [size 1..8192] [frames 1..100000]");
    gpu::Context ctx = gpu::createContext({});
    VkCommandPool pool = gpu::createCommandPool(ctx.device, ctx.queueFamily);
    const scene::Scene scene = scene::makeBuiltinScene();
    render::GpuScene gpuScene = render::uploadScene(ctx, pool, scene);
    std::printf("built-in scene, %ux%u, %d frames per configuration (module GPU time: median)\n",
                size, size, frames);
    for (uint32_t slots : {1u, 2u}) {
      for (bool moving : {false, true}) {
        const Result r = run(ctx, pool, scene, gpuScene, size, slots, moving, frames);
        std::printf("%u frame%s in flight, objects %-8s  module GPU %7.2f ms   wall %7.2f ms/frame\n",
                    slots, slots > 1 ? "s" : " ", moving ? "moving" : "still", r.moduleGpuMs,
                    r.wallMsPerFrame);
      }
    }
    render::destroyGpuScene(ctx.device, gpuScene);
    vkDestroyCommandPool(ctx.device, pool, nullptr);
    gpu::destroyContext(ctx);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "specular_api_timing: %s\n", error.what());
    return 1;
  }
  return 0;
}

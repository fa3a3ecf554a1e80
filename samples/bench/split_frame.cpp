#include "samples/bench/split_frame.h"

#include <algorithm>
#include <chrono>
#include <functional>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/render/forward_pass.h"
#include "engine/render/frame_readback.h"
#include "engine/render/renderer.h"
#include "samples/bench/bench_stats.h"

namespace spec::bench {
namespace {

double timedSubmit(const gpu::Context& ctx, VkCommandPool pool,
                   const std::function<void(VkCommandBuffer)>& record) {
  const auto start = std::chrono::steady_clock::now();
  gpu::submitAndWait(ctx, pool, record);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The module's frame in waited submissions, one per pass: at each pass the
// module reports (SpecularFrameDesc::passRecorded) the command buffer is
// ended, submitted, waited for and begun again.
class ModulePassTimer {
 public:
  ModulePassTimer(const gpu::Context& ctx, VkCommandPool pool, std::vector<PassWall>& out)
      : ctx_(ctx), pool_(pool), out_(out) {
    cmd_ = gpu::allocateCommandBuffer(ctx.device, pool);
    fence_ = gpu::createFence(ctx.device);
    begin();
  }
  ~ModulePassTimer() {
    vkDestroyFence(ctx_.device, fence_, nullptr);
    vkFreeCommandBuffers(ctx_.device, pool_, 1, &cmd_);
  }
  ModulePassTimer(const ModulePassTimer&) = delete;
  ModulePassTimer& operator=(const ModulePassTimer&) = delete;

  VkCommandBuffer commandBuffer() const { return cmd_; }
  static void onPass(void* user, const char* pass, VkCommandBuffer cmd) {
    auto* self = static_cast<ModulePassTimer*>(user);
    if (cmd != self->cmd_) fail("split frame", "the module recorded into another command buffer");
    self->finish(pass);
    self->begin();
  }
  // Submits what follows the last pass (handing the targets back).
  void finish(const std::string& name) {
    VK_CHECK(vkEndCommandBuffer(cmd_));
    VK_CHECK(vkResetFences(ctx_.device, 1, &fence_));
    gpu::submit(ctx_.queue, cmd_, fence_);
    gpu::waitForFence(ctx_.device, fence_);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    // A pass recorded once per reflector reports one total.
    auto same = std::find_if(out_.begin(), out_.end(), [&](const PassWall& p) { return p.name == name; });
    if (same != out_.end()) same->milliseconds += ms;
    else out_.push_back({name, ms});
  }

 private:
  void begin() {
    VK_CHECK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd_, &info));
    start_ = std::chrono::steady_clock::now();
  }

  const gpu::Context& ctx_;
  VkCommandPool pool_;
  std::vector<PassWall>& out_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::chrono::steady_clock::time_point start_;
};

std::vector<PassWall> timeExactPasses(const gpu::Context& ctx, VkCommandPool pool, reflection::ReflectionRenderer& r,
                                      const scene::Camera& camera) {
  std::vector<PassWall> passes;
  ModulePassTimer timer(ctx, pool, passes);
  r.exact.passRecorded = &ModulePassTimer::onPass;
  r.exact.passRecordedUserData = &timer;
  try {
    host::recordRenderHost(timer.commandBuffer(), r.exact, *r.renderer, camera, r.renderer->targets, 0);
  } catch (...) {
    r.exact.passRecorded = nullptr;
    throw;
  }
  r.exact.passRecorded = nullptr;
  r.exact.passRecordedUserData = nullptr;
  timer.finish("hand-back");
  return passes;
}

}  // namespace

std::vector<PassWall> timeSplitFrame(const gpu::Context& ctx, VkCommandPool pool,
                                     reflection::ReflectionRenderer& r, const scene::Camera& camera) {
  render::Renderer& renderer = *r.renderer;
  if (!renderer.shadowsDrawn) fail("split frame", "draw one frame first: the shadow maps are drawn once");
  const VkExtent2D extent = renderer.targets.extent;
  const gpu_shared::FrameData frame = render::frameData(camera, *r.gpuScene, extent);
  std::vector<PassWall> passes;
  passes.push_back({"forward", timedSubmit(ctx, pool, [&](VkCommandBuffer cmd) {
                      render::recordForwardPass(cmd, renderer.forwardPass, *r.gpuScene, renderer.targets, frame);
                    })});
  if (r.method != reflection::ReflectionMethod::None) {
    if (r.method == reflection::ReflectionMethod::EnvMap) reflection::prepareEnvMapReflections(r.envMap, camera, extent);
    if (r.method == reflection::ReflectionMethod::Exact) {
      // The module's own passes, then their sum as the method's one figure.
      double total = 0.0;
      for (const PassWall& pass : timeExactPasses(ctx, pool, r, camera)) {
        passes.push_back({"module " + pass.name, pass.milliseconds});
        total += pass.milliseconds;
      }
      passes.push_back({"reflections", total});
    } else {
      passes.push_back({"reflections", timedSubmit(ctx, pool, [&](VkCommandBuffer cmd) {
                          reflection::recordEnvMapReflections(cmd, r.envMap, renderer.targets);
                        })});
    }
  }
  render::FrameReadback readback = render::createFrameReadback(ctx, extent);
  passes.push_back({"readback", timedSubmit(ctx, pool, [&](VkCommandBuffer cmd) {
                      render::recordReadback(cmd, renderer.targets, readback);
                    })});
  render::destroyFrameReadback(ctx.device, readback);
  return passes;
}

void measureVariants(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                     const scene::Camera& camera, int repeats, std::vector<GpuVariant>& variants) {
  for (GpuVariant& v : variants) {
    v.renderer = reflection::createReflectionRenderer(ctx, pool, scene, v.options);
    v.first = reflection::renderReflectionFrame(ctx, pool, v.renderer, camera);
  }
  for (int round = 0; round < repeats; ++round) {
    for (GpuVariant& v : variants) {
      v.samples["wall"].push_back(reflection::renderReflectionFrame(ctx, pool, v.renderer, camera).wallMilliseconds);
      for (const PassWall& pass : timeSplitFrame(ctx, pool, v.renderer, camera))
        v.samples["pass " + pass.name].push_back(pass.milliseconds);
    }
  }
  for (GpuVariant& v : variants) reflection::destroyReflectionRenderer(ctx.device, v.renderer);
}

double medianOf(const GpuVariant& v, const std::string& key) {
  auto found = v.samples.find(key);
  return found == v.samples.end() ? 0.0 : median(found->second);
}

}  // namespace spec::bench

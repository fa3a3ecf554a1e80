#include "samples/bench/split_frame.h"

#include <chrono>
#include <functional>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/render/forward_pass.h"
#include "engine/render/frame_readback.h"
#include "engine/render/renderer.h"

namespace spec::bench {
namespace {

double timedSubmit(const gpu::Context& ctx, VkCommandPool pool,
                   const std::function<void(VkCommandBuffer)>& record) {
  const auto start = std::chrono::steady_clock::now();
  gpu::submitAndWait(ctx, pool, record);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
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
    passes.push_back({"reflections", timedSubmit(ctx, pool, [&](VkCommandBuffer cmd) {
                        if (r.method == reflection::ReflectionMethod::Exact)
                          host::recordRenderHost(cmd, r.exact, renderer, camera, renderer.targets, 0);
                        else
                          reflection::recordEnvMapReflections(cmd, r.envMap, renderer.targets);
                      })});
  }
  render::FrameReadback readback = render::createFrameReadback(ctx, extent);
  passes.push_back({"readback", timedSubmit(ctx, pool, [&](VkCommandBuffer cmd) {
                      render::recordReadback(cmd, renderer.targets, readback);
                    })});
  render::destroyFrameReadback(ctx.device, readback);
  return passes;
}

}  // namespace spec::bench

#pragma once
// The frame API a host uses: a Renderer draws a GpuScene into its own frame
// targets with a camera, into a command buffer the caller owns.
//
//   Renderer renderer = createRenderer(ctx, gpuScene, 512, 512);
//   recordFrame(cmd, renderer, camera, hooks);  // shadow + forward + hooks
//   ... submit, wait ...
//   std::vector<gpu::PassTime> times = readPassTimes(ctx.device, renderer);
//
// or, for tools and tests, renderToImage(...) which does all of it and reads
// the pixels back. The scene must outlive the renderer. One frame in flight:
// record the next frame only after the previous submission finished (the
// frame targets and timestamp queries are reused).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/timestamps.h"
#include "engine/image/image.h"
#include "engine/render/forward_pass.h"
#include "engine/render/frame_targets.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/shadow_pass.h"
#include "engine/scene/scene.h"

namespace spec::gpu {
struct Context;
}

namespace spec::render {

struct RendererOptions {
  ShadowSettings shadows;
  // A GpuScene never changes, so by default the shadow maps are drawn by the
  // first recorded frame only (which must then be submitted before later
  // frames run); true redraws them every frame, e.g. to time them.
  bool redrawShadowsEveryFrame = false;
  // The forward pass skips instances whose bounds lie outside the view frustum.
  bool cullOutsideView = true;
};

struct Renderer {
  const GpuScene* scene = nullptr;
  ShadowPass shadowPass;
  ForwardPass forwardPass;
  FrameTargets targets;
  gpu::TimestampQueries timestamps;  // pool is null when the queue has no timestamps
  RendererOptions options;
  bool shadowsDrawn = false;  // by a frame already recorded
  uint32_t forwardDraws = 0;  // instances the last recorded forward pass drew
};

// Throws spec::Error for a zero size or bad shadow settings.
Renderer createRenderer(const gpu::Context& ctx, VkCommandPool pool, const GpuScene& scene,
                        uint32_t width, uint32_t height, const RendererOptions& options = {});
void destroyRenderer(VkDevice device, Renderer& renderer);

// Records one frame into `cmd` (begun by the caller, outside any rendering):
// timestamp reset, the "shadow" pass (first frame only, unless
// options.redrawShadowsEveryFrame), the "forward" pass, then `hooks` in order,
// timed together as "hooks" when there are any. Afterwards the targets
// are in the uses renderer.targets names (the attachment uses, unless a hook
// says otherwise by the contract in frame_targets.h). Throws spec::Error for a
// camera with non-finite values or a bad near/far/field of view.
void recordFrame(VkCommandBuffer cmd, Renderer& renderer, const scene::Camera& camera,
                 std::span<const FrameHook> hooks = {});

// GPU time per pass of the last recorded frame, in record order; call after
// its submission finished. Empty when the device has no timestamps.
std::vector<gpu::PassTime> readPassTimes(VkDevice device, const Renderer& renderer);

struct RenderedFrame {
  image::ImageRGBA image;             // linear radiance, row 0 at the top
  std::vector<uint32_t> instanceIds;  // instance index + 1 per pixel, 0: background
  std::vector<gpu::PassTime> passTimes;
};

// recordFrame, then copies colour and instance ids to host memory ("readback",
// also timed), submits on ctx.queue and waits. Leaves the targets in
// TRANSFER_SRC use (recorded in renderer.targets).
RenderedFrame renderToImage(const gpu::Context& ctx, VkCommandPool pool, Renderer& renderer,
                            const scene::Camera& camera, std::span<const FrameHook> hooks = {});

// The per-frame push constant for `camera` at the targets' aspect ratio.
gpu_shared::FrameData frameData(const scene::Camera& camera, const GpuScene& scene,
                                VkExtent2D extent);

}  // namespace spec::render

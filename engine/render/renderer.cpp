#include "engine/render/renderer.h"

#include <cmath>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/render/frame_readback.h"
#include "engine/render/scope_guard.h"
#include "engine/scene/camera.h"

namespace spec::render {

namespace {

constexpr uint32_t kMaxTimedPasses = 4;  // shadow, forward, hooks, readback

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void checkCamera(const scene::Camera& camera) {
  const std::string label = camera.name.empty() ? "camera" : "camera '" + camera.name + "'";
  if (!finite(camera.eye) || !finite(camera.target) || !finite(camera.up) ||
      !std::isfinite(camera.yfovDegrees) || !std::isfinite(camera.znear) ||
      !std::isfinite(camera.zfar))
    fail(label, "values are not finite");
  const glm::vec3 forward = camera.target - camera.eye;
  if (glm::length(forward) < 1.0e-12f) fail(label, "eye and target coincide");
  if (glm::length(glm::cross(glm::normalize(forward), camera.up)) < 1.0e-6f)
    fail(label, "up is parallel to the view direction");
  if (!(camera.yfovDegrees > 0.0f && camera.yfovDegrees < 180.0f))
    fail(label, "field of view " + std::to_string(camera.yfovDegrees) + " outside (0, 180)");
  if (!(camera.znear > 0.0f && camera.zfar > camera.znear))
    fail(label, "needs 0 < znear < zfar");
}

}  // namespace

gpu_shared::FrameData frameData(const scene::Camera& camera, const GpuScene& scene,
                                VkExtent2D extent) {
  checkCamera(camera);
  gpu_shared::FrameData frame{};
  const float aspect = float(extent.width) / float(extent.height);
  frame.viewProjection = scene::projectionMatrix(camera, aspect) * scene::viewMatrix(camera);
  frame.eye = glm::vec4(camera.eye, 1.0f);
  frame.lightCount = uint32_t(scene.lightData.size());
  return frame;
}

Renderer createRenderer(const gpu::Context& ctx, VkCommandPool pool, const GpuScene& scene,
                        uint32_t width, uint32_t height, const RendererOptions& options) {
  Renderer renderer;
  renderer.scene = &scene;
  renderer.options = options;
  ScopeGuard cleanup([&] { destroyRenderer(ctx.device, renderer); });
  renderer.targets = createFrameTargets(ctx, width, height);
  renderer.shadowPass = createShadowPass(ctx, pool, scene, options.shadows);
  renderer.forwardPass = createForwardPass(ctx, scene, renderer.shadowPass);
  renderer.forwardPass.cullOutsideView = options.cullOutsideView;
  if (ctx.timestampValidBits != 0)
    renderer.timestamps = gpu::createTimestampQueries(ctx, kMaxTimedPasses);
  cleanup.dismiss();
  return renderer;
}

void destroyRenderer(VkDevice device, Renderer& renderer) {
  if (renderer.timestamps.pool) gpu::destroyTimestampQueries(device, renderer.timestamps);
  destroyForwardPass(device, renderer.forwardPass);
  destroyShadowPass(device, renderer.shadowPass);
  destroyFrameTargets(device, renderer.targets);
  renderer = Renderer{};
}

namespace {

// Brackets a pass with timestamps when the device has them.
class TimedPass {
 public:
  TimedPass(VkCommandBuffer cmd, gpu::TimestampQueries& queries, const char* name)
      : cmd_(cmd), queries_(queries) {
    if (queries_.pool) pass_ = gpu::beginPass(cmd_, queries_, name);
  }
  ~TimedPass() {
    if (queries_.pool) gpu::endPass(cmd_, queries_, pass_);
  }
  TimedPass(const TimedPass&) = delete;
  TimedPass& operator=(const TimedPass&) = delete;

 private:
  VkCommandBuffer cmd_;
  gpu::TimestampQueries& queries_;
  uint32_t pass_ = 0;
};

}  // namespace

void recordFrame(VkCommandBuffer cmd, Renderer& renderer, const scene::Camera& camera,
                 std::span<const FrameHook> hooks) {
  const GpuScene& scene = *renderer.scene;
  const gpu_shared::FrameData frame = frameData(camera, scene, renderer.targets.extent);
  if (renderer.timestamps.pool) gpu::resetTimestamps(cmd, renderer.timestamps);
  if (!renderer.shadowsDrawn || renderer.options.redrawShadowsEveryFrame) {
    TimedPass timed(cmd, renderer.timestamps, "shadow");
    recordShadowPass(cmd, renderer.shadowPass, scene);
    renderer.shadowsDrawn = true;
  }
  {
    TimedPass timed(cmd, renderer.timestamps, "forward");
    renderer.forwardDraws = recordForwardPass(cmd, renderer.forwardPass, scene, renderer.targets, frame);
  }
  if (!hooks.empty()) {
    TimedPass timed(cmd, renderer.timestamps, "hooks");
    for (const FrameHook& hook : hooks) hook(cmd, renderer.targets);
  }
}

std::vector<gpu::PassTime> readPassTimes(VkDevice device, const Renderer& renderer) {
  if (!renderer.timestamps.pool) return {};
  return gpu::readTimestamps(device, renderer.timestamps);
}

RenderedFrame renderToImage(const gpu::Context& ctx, VkCommandPool pool, Renderer& renderer,
                            const scene::Camera& camera, std::span<const FrameHook> hooks) {
  const VkExtent2D extent = renderer.targets.extent;
  FrameReadback readback = createFrameReadback(ctx, extent);
  ScopeGuard cleanup([&] { destroyFrameReadback(ctx.device, readback); });
  gpu::submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    recordFrame(cmd, renderer, camera, hooks);
    TimedPass timed(cmd, renderer.timestamps, "readback");
    recordReadback(cmd, renderer.targets, readback);
  });
  RenderedFrame result;
  result.image = readColor(ctx.device, readback, extent);
  result.instanceIds = readInstanceIds(ctx.device, readback, extent);
  result.passTimes = readPassTimes(ctx.device, renderer);
  return result;
}

}  // namespace spec::render

#include "engine/render/frame_targets.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/context.h"
#include "engine/render/scope_guard.h"

namespace spec::render {

FrameTargets createFrameTargets(const gpu::Context& ctx, uint32_t width, uint32_t height) {
  if (width == 0 || height == 0)
    fail("frame targets", "size " + std::to_string(width) + "x" + std::to_string(height) +
                              " is empty");
  FrameTargets targets;
  targets.extent = {width, height};
  ScopeGuard cleanup([&] { destroyFrameTargets(ctx.device, targets); });
  targets.color = gpu::createImage2D(
      ctx, targets.extent, kColorFormat,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT);
  targets.depthStencil =
      gpu::createDepthStencilImage(ctx, targets.extent, VK_IMAGE_USAGE_SAMPLED_BIT, kDepthStencilFormat);
  targets.instanceId = gpu::createImage2D(
      ctx, targets.extent, kInstanceIdFormat,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  cleanup.dismiss();
  return targets;
}

void destroyFrameTargets(VkDevice device, FrameTargets& targets) {
  gpu::destroyImage(device, targets.color);
  gpu::destroyImage(device, targets.depthStencil);
  gpu::destroyImage(device, targets.instanceId);
}

}  // namespace spec::render

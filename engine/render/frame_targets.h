#pragma once
// The images a frame renders into, and the contract with host passes (hooks)
// recorded after the opaque pass:
// - color: R32G32B32A32_SFLOAT linear radiance (full float, so comparisons with
//   the reference are not limited by half precision); alpha 1 on surfaces,
//   background (0, 0, 0, 0).
// - depthStencil: D32_SFLOAT_S8_UINT, depth cleared to 1 (LESS test), stencil
//   cleared to 0 and left for hosts (the forward pass does not touch it).
// - instanceId: R32_UINT, instance index + 1 of the visible surface, 0 on
//   background.
// When a hook runs, each image is in the ImageUse named here (layout, and the
// stages and accesses of its last use, all writes of the forward pass done at
// those stages); a hook transitions from that use as it needs, and must return
// each image in the same use before it returns, since readback starts from it.
#include <cstdint>
#include <functional>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/barriers.h"
#include "engine/gpu/image.h"

namespace spec::gpu {
struct Context;
}

namespace spec::render {

inline constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kDepthStencilFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;
inline constexpr VkFormat kInstanceIdFormat = VK_FORMAT_R32_UINT;

struct FrameTargets {
  VkExtent2D extent{0, 0};
  gpu::Image color;
  gpu::Image depthStencil;  // view: depth + stencil; depthView: depth only
  gpu::Image instanceId;
  gpu::ImageUse colorUse = gpu::image_use::ColorAttachment;
  gpu::ImageUse depthStencilUse = gpu::image_use::DepthStencilAttachment;
  gpu::ImageUse instanceIdUse = gpu::image_use::ColorAttachment;
};

// A host pass recorded into the frame after the opaque pass, before readback.
using FrameHook = std::function<void(VkCommandBuffer, const FrameTargets&)>;

// Usage: attachments, sampled and transfer source (all three), storage for
// colour (so compute passes may write it). Throws spec::Error for a zero size.
FrameTargets createFrameTargets(const gpu::Context& ctx, uint32_t width, uint32_t height);
void destroyFrameTargets(VkDevice device, FrameTargets& targets);

}  // namespace spec::render

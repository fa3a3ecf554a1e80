#pragma once
// Copies the colour and instance-id targets into host-readable buffers inside
// the frame's command buffer, so a readback costs no extra submission.
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/buffer.h"
#include "engine/image/image.h"
#include "engine/render/frame_targets.h"

namespace spec::gpu {
struct Context;
}

namespace spec::render {

struct FrameReadback {
  gpu::Buffer color;       // RGBA32F texels, tightly packed rows (Readback domain)
  gpu::Buffer instanceId;  // uint32 per pixel
};

FrameReadback createFrameReadback(const gpu::Context& ctx, VkExtent2D extent);
void destroyFrameReadback(VkDevice device, FrameReadback& readback);

// Moves colour and ids from their current uses to TRANSFER_SRC (recorded in
// `targets`), copies them, and makes the copies available to the host.
void recordReadback(VkCommandBuffer cmd, FrameTargets& targets, const FrameReadback& readback);

// After the submission's fence: invalidates and unpacks the buffers.
image::ImageRGBA readColor(VkDevice device, const FrameReadback& readback, VkExtent2D extent);
std::vector<uint32_t> readInstanceIds(VkDevice device, const FrameReadback& readback,
                                      VkExtent2D extent);

}  // namespace spec::render

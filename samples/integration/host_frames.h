#pragma once
// The host's frames in flight: per slot, a command buffer, a fence, the frame's
// uniforms and descriptor set, the colour (RGBA16F) and depth (D32_SFLOAT)
// targets and a readback buffer. A slot is reused only after its fence says
// the GPU finished the frame last recorded in it.
#include <cstdint>
#include <vector>

#include "samples/integration/host_forward.h"
#include "samples/integration/host_shadows.h"

namespace spec::integration {

constexpr VkFormat kHostColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kHostDepthFormat = VK_FORMAT_D32_SFLOAT;

struct FrameSlot {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  bool inFlight = false;   // submitted and not yet waited for
  uint32_t frame = 0;      // the animation frame last recorded in this slot
  HostBuffer uniforms;     // HostFrameUniforms
  VkDescriptorSet set = VK_NULL_HANDLE;
  HostImage color;
  HostImage depth;
  HostImage shadow;                      // D32_SFLOAT array, one layer per light
  std::vector<VkImageView> shadowLayers;  // a 2D view per layer, to draw it
  HostBuffer readback;     // the colour target, tightly packed RGBA16F rows
};

struct HostFrames {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
  VkExtent2D extent{};
  std::vector<FrameSlot> slots;
};

HostFrames createHostFrames(const HostVulkan& vk, const HostForward& forward,
                            const HostShadowPass& shadows, uint32_t slotCount, VkExtent2D extent,
                            uint32_t shadowLayers);
// Waits for every slot's fence first.
void destroyHostFrames(const HostVulkan& vk, HostFrames& frames);

// Waits for the slot's last frame (if any) to finish.
void waitForSlot(VkDevice device, FrameSlot& slot);

// Before the shadow and forward passes: colour, depth and shadow map from
// whatever the slot's last frame left (contents discarded) to attachment layouts.
void recordTargetsToAttachments(VkCommandBuffer cmd, const FrameSlot& slot);
// After the shadow pass: the shadow map to DEPTH_READ_ONLY_OPTIMAL for the
// fragment shaders of the forward pass and of the module.
void recordShadowsToReaders(VkCommandBuffer cmd, const FrameSlot& slot);
// After the forward pass, before the module: colour stays an attachment (the
// module blends onto it), depth becomes DEPTH_READ_ONLY_OPTIMAL for the
// module's fragment-shader reads (its mask source).
void recordTargetsToModule(VkCommandBuffer cmd, const FrameSlot& slot);
// After the module: colour to TRANSFER_SRC, copied into the slot's readback
// buffer, made visible to the host.
void recordColorReadback(VkCommandBuffer cmd, const FrameSlot& slot, VkExtent2D extent);

}  // namespace spec::integration

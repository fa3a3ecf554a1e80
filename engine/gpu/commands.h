#pragma once
// Command pools, one-shot submissions that wait on a fence (for uploads and
// readbacks: never vkQueueWaitIdle), and reusable per-frame command buffers.
// A command pool and the buffers from it are externally synchronized: use each
// pool from one thread at a time.
#include <cstdint>
#include <functional>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct Context;

// RESET_COMMAND_BUFFER by default so buffers from it can be re-recorded.
VkCommandPool createCommandPool(
    VkDevice device, uint32_t queueFamily,
    VkCommandPoolCreateFlags flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);

VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool);

VkFence createFence(VkDevice device, bool signaled = false);

// Waits for `fence`; throws spec::Error after `timeoutNs` (a hung or lost
// device must fail a test, not hang it).
inline constexpr uint64_t kDefaultFenceTimeoutNs = 120'000'000'000ull;  // 2 minutes
void waitForFence(VkDevice device, VkFence fence, uint64_t timeoutNs = kDefaultFenceTimeoutNs);

// vkQueueSubmit2 of one command buffer, signalling `fence` (may be null).
void submit(VkQueue queue, VkCommandBuffer cmd, VkFence fence);

// Records `record` into a fresh one-time command buffer from `pool`, submits
// it to ctx.queue and waits on a fence. Synchronization with earlier and later
// GPU work is the recorder's business (a fence wait orders the host, not the
// device's memory accesses).
void submitAndWait(const Context& ctx, VkCommandPool pool,
                   const std::function<void(VkCommandBuffer)>& record);

// A command buffer re-recorded every frame, with the fence of its last
// submission: beginFrame waits for that submission before reusing the buffer.
struct FrameCommands {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence done = VK_NULL_HANDLE;  // created signalled: the first beginFrame does not wait
};

FrameCommands createFrameCommands(VkDevice device, uint32_t queueFamily);
void destroyFrameCommands(VkDevice device, FrameCommands& frame);

// Waits for the previous submission, resets the pool and begins recording.
VkCommandBuffer beginFrame(VkDevice device, FrameCommands& frame);
// Ends recording and submits, signalling frame.done.
void submitFrame(VkQueue queue, FrameCommands& frame);
// Waits for the last submitFrame (before reading its results on the host).
void waitFrame(VkDevice device, const FrameCommands& frame);

}  // namespace spec::gpu

#include "engine/gpu/commands.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"

namespace spec::gpu {

VkCommandPool createCommandPool(VkDevice device, uint32_t queueFamily,
                                VkCommandPoolCreateFlags flags) {
  VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  info.flags = flags;
  info.queueFamilyIndex = queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(device, &info, nullptr, &pool));
  return pool;
}

VkCommandBuffer allocateCommandBuffer(VkDevice device, VkCommandPool pool) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = pool;
  info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device, &info, &cmd));
  return cmd;
}

VkFence createFence(VkDevice device, bool signaled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  info.flags = signaled ? VK_FENCE_CREATE_SIGNALED_BIT : 0;
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &info, nullptr, &fence));
  return fence;
}

void waitForFence(VkDevice device, VkFence fence, uint64_t timeoutNs) {
  const VkResult result = vkWaitForFences(device, 1, &fence, VK_TRUE, timeoutNs);
  if (result == VK_TIMEOUT)
    fail("vkWaitForFences", "GPU work did not finish within " +
                                std::to_string(timeoutNs / 1'000'000'000ull) +
                                " s (hung or lost device?)");
  VK_CHECK(result);
}

void submit(VkQueue queue, VkCommandBuffer cmd, VkFence fence) {
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  info.commandBufferInfoCount = 1;
  info.pCommandBufferInfos = &cmdInfo;
  VK_CHECK(vkQueueSubmit2(queue, 1, &info, fence));
}

void submitAndWait(const Context& ctx, VkCommandPool pool,
                   const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBuffer cmd = allocateCommandBuffer(ctx.device, pool);
  VkFence fence = VK_NULL_HANDLE;
  // Also when the recorder throws.
  ScopeExit cleanup([&] {
    if (fence) vkDestroyFence(ctx.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.device, pool, 1, &cmd);
  });

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  fence = createFence(ctx.device);
  submit(ctx.queue, cmd, fence);
  waitForFence(ctx.device, fence);
}

FrameCommands createFrameCommands(VkDevice device, uint32_t queueFamily) {
  FrameCommands frame;
  frame.pool = createCommandPool(device, queueFamily, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
  frame.cmd = allocateCommandBuffer(device, frame.pool);
  frame.done = createFence(device, /*signaled=*/true);
  return frame;
}

void destroyFrameCommands(VkDevice device, FrameCommands& frame) {
  if (frame.done) vkDestroyFence(device, frame.done, nullptr);
  if (frame.pool) vkDestroyCommandPool(device, frame.pool, nullptr);  // frees frame.cmd
  frame = {};
}

VkCommandBuffer beginFrame(VkDevice device, FrameCommands& frame) {
  waitForFence(device, frame.done);
  VK_CHECK(vkResetFences(device, 1, &frame.done));
  VK_CHECK(vkResetCommandPool(device, frame.pool, 0));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(frame.cmd, &begin));
  return frame.cmd;
}

void submitFrame(VkQueue queue, FrameCommands& frame) {
  VK_CHECK(vkEndCommandBuffer(frame.cmd));
  submit(queue, frame.cmd, frame.done);
}

void waitFrame(VkDevice device, const FrameCommands& frame) { waitForFence(device, frame.done); }

}  // namespace spec::gpu

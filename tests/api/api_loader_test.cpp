// The module loads every Vulkan function through the host's
// vkGetInstanceProcAddr / vkGetDeviceProcAddr. The integration host (its own
// device, libvulkan's prototypes, the installed shared library) hands the
// module counting wrappers of both; whatever the module records or creates
// over two frames must have gone through them. A module that called
// libvulkan's exported entry points instead would leave every counter at zero.
// The host also hands in a pipeline cache, which every pipeline the module
// creates must have been created through.
#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <vulkan/vulkan.h>

#include "samples/integration/host_engine.h"

namespace {

// The loader's entry points behind each wrapper, set when the module asks.
PFN_vkCmdDispatch realCmdDispatch = nullptr;
PFN_vkCmdDrawIndexedIndirect realCmdDrawIndexedIndirect = nullptr;
PFN_vkCmdPipelineBarrier2 realCmdPipelineBarrier2 = nullptr;
PFN_vkCreateBuffer realCreateBuffer = nullptr;
PFN_vkQueueSubmit realQueueSubmit = nullptr;
PFN_vkQueueSubmit2 realQueueSubmit2 = nullptr;
PFN_vkCreateComputePipelines realCreateComputePipelines = nullptr;
PFN_vkCreateGraphicsPipelines realCreateGraphicsPipelines = nullptr;

std::atomic<int> dispatches{0};
std::atomic<int> indirectDraws{0};
std::atomic<int> barriers{0};
std::atomic<int> buffersCreated{0};
std::atomic<int> submits{0};
std::atomic<int> deviceLookups{0};
std::atomic<int> pipelines{0};
std::atomic<int> pipelinesWithoutCache{0};  // created with no VkPipelineCache

void countPipelines(VkPipelineCache cache, uint32_t count) {
  pipelines += int(count);
  if (!cache) pipelinesWithoutCache += int(count);
}

VKAPI_ATTR void VKAPI_CALL countCmdDispatch(VkCommandBuffer cmd, uint32_t x, uint32_t y,
                                            uint32_t z) {
  ++dispatches;
  realCmdDispatch(cmd, x, y, z);
}
VKAPI_ATTR void VKAPI_CALL countCmdDrawIndexedIndirect(VkCommandBuffer cmd, VkBuffer buffer,
                                                       VkDeviceSize offset, uint32_t drawCount,
                                                       uint32_t stride) {
  ++indirectDraws;
  realCmdDrawIndexedIndirect(cmd, buffer, offset, drawCount, stride);
}
VKAPI_ATTR void VKAPI_CALL countCmdPipelineBarrier2(VkCommandBuffer cmd,
                                                    const VkDependencyInfo* dependency) {
  ++barriers;
  realCmdPipelineBarrier2(cmd, dependency);
}
VKAPI_ATTR VkResult VKAPI_CALL countCreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                                 const VkAllocationCallbacks* allocator,
                                                 VkBuffer* buffer) {
  ++buffersCreated;
  return realCreateBuffer(device, info, allocator, buffer);
}
VKAPI_ATTR VkResult VKAPI_CALL countQueueSubmit(VkQueue queue, uint32_t count,
                                                const VkSubmitInfo* submitInfo, VkFence fence) {
  ++submits;
  return realQueueSubmit(queue, count, submitInfo, fence);
}
VKAPI_ATTR VkResult VKAPI_CALL countQueueSubmit2(VkQueue queue, uint32_t count,
                                                 const VkSubmitInfo2* submitInfo, VkFence fence) {
  ++submits;
  return realQueueSubmit2(queue, count, submitInfo, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL countCreateComputePipelines(
    VkDevice device, VkPipelineCache cache, uint32_t count, const VkComputePipelineCreateInfo* infos,
    const VkAllocationCallbacks* allocator, VkPipeline* out) {
  countPipelines(cache, count);
  return realCreateComputePipelines(device, cache, count, infos, allocator, out);
}
VKAPI_ATTR VkResult VKAPI_CALL countCreateGraphicsPipelines(
    VkDevice device, VkPipelineCache cache, uint32_t count, const VkGraphicsPipelineCreateInfo* infos,
    const VkAllocationCallbacks* allocator, VkPipeline* out) {
  countPipelines(cache, count);
  return realCreateGraphicsPipelines(device, cache, count, infos, allocator, out);
}

// Remembers `real` in `slot` and hands out `wrapper` in its place.
template <typename Function>
PFN_vkVoidFunction substitute(Function& slot, PFN_vkVoidFunction real, Function wrapper) {
  slot = reinterpret_cast<Function>(real);
  return reinterpret_cast<PFN_vkVoidFunction>(wrapper);
}

// The wrapper for `name` (remembering the real one), or `real` itself.
PFN_vkVoidFunction wrap(const char* name, PFN_vkVoidFunction real) {
  if (!real) return real;
  const auto is = [name](const char* n) { return std::strcmp(name, n) == 0; };
  if (is("vkCmdDispatch")) return substitute(realCmdDispatch, real, countCmdDispatch);
  if (is("vkCmdDrawIndexedIndirect"))
    return substitute(realCmdDrawIndexedIndirect, real, countCmdDrawIndexedIndirect);
  if (is("vkCmdPipelineBarrier2"))
    return substitute(realCmdPipelineBarrier2, real, countCmdPipelineBarrier2);
  if (is("vkCreateBuffer")) return substitute(realCreateBuffer, real, countCreateBuffer);
  if (is("vkCreateComputePipelines"))
    return substitute(realCreateComputePipelines, real, countCreateComputePipelines);
  if (is("vkCreateGraphicsPipelines"))
    return substitute(realCreateGraphicsPipelines, real, countCreateGraphicsPipelines);
  if (is("vkQueueSubmit")) return substitute(realQueueSubmit, real, countQueueSubmit);
  if (is("vkQueueSubmit2")) return substitute(realQueueSubmit2, real, countQueueSubmit2);
  return real;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetDeviceProcAddr(VkDevice device,
                                                                   const char* name) {
  ++deviceLookups;
  return wrap(name, vkGetDeviceProcAddr(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL countingGetInstanceProcAddr(VkInstance instance,
                                                                     const char* name) {
  if (std::strcmp(name, "vkGetDeviceProcAddr") == 0)
    return reinterpret_cast<PFN_vkVoidFunction>(countingGetDeviceProcAddr);
  return wrap(name, vkGetInstanceProcAddr(instance, name));
}

TEST(ApiLoader, EveryCallOfAFrameGoesThroughTheHostsProcAddr) {
  spec::integration::HostOptions options;
  options.width = 64;
  options.height = 64;
  options.frames = 2;
  options.framesInFlight = 2;
  options.validation = true;
  options.moduleGetInstanceProcAddr = countingGetInstanceProcAddr;
  options.moduleGetDeviceProcAddr = countingGetDeviceProcAddr;
  const spec::integration::HostRun run = spec::integration::runHost(options);
  for (const std::string& message : run.messages) ADD_FAILURE() << message;

  // Per frame the module solves (compute dispatches), draws the compacted
  // triangles indirectly and synchronizes its own passes; its per-slot
  // buffers are created on the way. The host's own calls bypass the wrappers.
  EXPECT_GT(dispatches.load(), 0);
  EXPECT_GT(indirectDraws.load(), 0);
  EXPECT_GT(barriers.load(), 0);
  EXPECT_GT(buffersCreated.load(), 0);
  // It records into the host's command buffers and never submits itself.
  EXPECT_EQ(submits.load(), 0);
  // Every pipeline it creates (the solver's compute variants included) goes
  // through the pipeline cache the host handed in.
  EXPECT_GT(pipelines.load(), 0);
  EXPECT_EQ(pipelinesWithoutCache.load(), 0);
  std::printf("through the host's getInstanceProcAddr: %d dispatches, %d indirect draws, "
              "%d barriers, %d buffers created, %d pipelines (%d without the host's cache), "
              "%d getDeviceProcAddr lookups\n",
              dispatches.load(), indirectDraws.load(), barriers.load(), buffersCreated.load(),
              pipelines.load(), pipelinesWithoutCache.load(), deviceLookups.load());
}

}  // namespace

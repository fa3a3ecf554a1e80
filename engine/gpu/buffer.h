#pragma once
// Buffers by memory purpose, and the two CPU<->GPU transfers every layer needs.
// Ownership is explicit: every createX has a destroyX (niagara's style); a
// forgotten destroy is reported by the validation layer at device destruction.
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/memory.h"

namespace spec::gpu {

struct Context;

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;  // non-null for Upload and Readback
  VkDeviceSize size = 0;
  MemoryDomain domain = MemoryDomain::DeviceLocal;
  MemorySource source;  // memory: its own, or a pool's range (at some offset)
};

// Memory from ctx.memoryPool when set; objects with ctx.allocationCallbacks.
// Every buffer also gets TRANSFER_SRC and TRANSFER_DST usage, so that
// uploadToBuffer and readBuffer always work on it. Throws spec::Error for a
// zero size.
Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryDomain domain);
void destroyBuffer(VkDevice device, Buffer& buffer);

// Writes `size` bytes at `offset`. Upload memory: a plain memcpy (the caller
// guarantees the GPU is not reading it). Otherwise a staging copy, submitted
// and waited for; the copy ends with a barrier that makes the data visible to
// every later command, so no further barrier is needed for it.
void uploadToBuffer(const Context& ctx, VkCommandPool pool, const Buffer& dst, const void* data,
                    VkDeviceSize size, VkDeviceSize offset = 0);

// Reads `size` bytes at `offset` into `out`, after every command submitted
// before the call has finished writing it (it submits a barrier and waits).
// DeviceLocal buffers go through a Readback staging copy.
void readBuffer(const Context& ctx, VkCommandPool pool, const Buffer& src, void* out,
                VkDeviceSize size, VkDeviceSize offset = 0);

// Makes device writes to a Readback buffer visible to the host; the writes
// must already be available to the host (a barrier with dstStage HOST and
// dstAccess HOST_READ, then a fence wait).
void invalidateBuffer(VkDevice device, const Buffer& buffer);

}  // namespace spec::gpu

#pragma once
// Device memory by purpose rather than by property flags (Granite's domains).
// A context without a memory pool gives each resource its own allocation (at
// the tools' scale, tens of buffers and images, far below
// maxMemoryAllocationCount); one with a pool (memory_pool.h, what the host API
// uses on a host's device) sub-allocates every buffer and image from a few
// large blocks.
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/memory_pool.h"

namespace spec::gpu {

struct Context;

// Where a resource's memory came from, so that its destroy call can give it
// back: its own allocation (pool null) or a range of a pool's block; and the
// host allocation callbacks its objects were created with.
struct MemorySource {
  MemoryPool* pool = nullptr;
  MemoryRange range{};
  const VkAllocationCallbacks* callbacks = nullptr;
};

// Memory bound to one resource at `offset`; `mapped` is its first byte when
// asked mapped (host-visible domains).
struct ResourceMemory {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  void* mapped = nullptr;
  MemorySource source;
};

enum class MemoryDomain {
  DeviceLocal,  // GPU-only; filled through a staging copy
  Upload,       // host-visible, coherent, persistently mapped: CPU writes, GPU reads
  Readback,     // host-visible, host-cached (when available), mapped: invalidate before reading
};

const char* memoryDomainName(MemoryDomain domain);

// Allocates memory of `domain` fitting `requirements`; throws spec::Error when
// the device has no such memory type.
VkDeviceMemory allocateMemory(const Context& ctx, const VkMemoryRequirements& requirements,
                              MemoryDomain domain);

// The memory type of `domain` fitting `requirements`; throws spec::Error when
// there is none.
uint32_t memoryTypeFor(const Context& ctx, const VkMemoryRequirements& requirements,
                       MemoryDomain domain);

// Memory for one resource: from ctx.memoryPool when set, else its own
// allocation (mapped whole when `mapped`). Either way with
// ctx.allocationCallbacks.
ResourceMemory allocateResourceMemory(const Context& ctx, const VkMemoryRequirements& requirements,
                                      MemoryDomain domain, bool mapped);
// Gives back what allocateResourceMemory gave (after the resource is destroyed).
void freeResourceMemory(VkDevice device, VkDeviceMemory memory, const MemorySource& source);

}  // namespace spec::gpu

#pragma once
// Device memory by purpose rather than by property flags (Granite's domains).
// One allocation per resource: at this project's scale (tens of buffers and
// images) that is far below maxMemoryAllocationCount and keeps ownership
// trivial. A suballocator (VMA) is the upgrade path if that ever changes.
#include <vulkan/vulkan.h>

namespace spec::gpu {

struct Context;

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

}  // namespace spec::gpu

#include "engine/gpu/memory.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/context.h"

namespace spec::gpu {
namespace {

// The first memory type allowed by `typeBits` that has all of `required`,
// preferring one that also has all of `preferred`; UINT32_MAX when none.
uint32_t findMemoryType(const VkPhysicalDeviceMemoryProperties& properties, uint32_t typeBits,
                        VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  uint32_t fallback = UINT32_MAX;
  for (uint32_t i = 0; i < properties.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = properties.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (fallback == UINT32_MAX) fallback = i;
  }
  return fallback;
}

}  // namespace

const char* memoryDomainName(MemoryDomain domain) {
  switch (domain) {
    case MemoryDomain::DeviceLocal: return "DeviceLocal";
    case MemoryDomain::Upload: return "Upload";
    case MemoryDomain::Readback: return "Readback";
  }
  return "unknown";
}

VkDeviceMemory allocateMemory(const Context& ctx, const VkMemoryRequirements& requirements,
                              MemoryDomain domain) {
  VkMemoryPropertyFlags required = 0;
  VkMemoryPropertyFlags preferred = 0;
  switch (domain) {
    case MemoryDomain::DeviceLocal:
      required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryDomain::Upload:
      // Write-combined memory is fine for sequential CPU writes.
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryDomain::Readback:
      // Uncached reads are very slow on discrete GPUs; cached memory needs an
      // invalidate unless it is also coherent.
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  const uint32_t type =
      findMemoryType(ctx.memoryProperties, requirements.memoryTypeBits, required, preferred);
  if (type == UINT32_MAX)
    fail(std::string("memory domain ") + memoryDomainName(domain),
         "no memory type fits (type bits " + std::to_string(requirements.memoryTypeBits) + ")");

  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(ctx.device, &info, nullptr, &memory));
  return memory;
}

}  // namespace spec::gpu

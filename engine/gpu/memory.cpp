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

uint32_t memoryTypeFor(const Context& ctx, const VkMemoryRequirements& requirements,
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
  return type;
}

VkDeviceMemory allocateMemory(const Context& ctx, const VkMemoryRequirements& requirements,
                              MemoryDomain domain) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = memoryTypeFor(ctx, requirements, domain);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(ctx.device, &info, ctx.allocationCallbacks, &memory));
  return memory;
}

ResourceMemory allocateResourceMemory(const Context& ctx, const VkMemoryRequirements& requirements,
                                      MemoryDomain domain, bool mapped) {
  ResourceMemory result;
  result.source.callbacks = ctx.allocationCallbacks;
  if (ctx.memoryPool) {
    result.source.pool = ctx.memoryPool;
    result.source.range =
        ctx.memoryPool->allocate(requirements, memoryTypeFor(ctx, requirements, domain), mapped);
    result.memory = result.source.range.memory;
    result.offset = result.source.range.offset;
    result.mapped = result.source.range.mapped;
    return result;
  }
  result.memory = allocateMemory(ctx, requirements, domain);
  if (mapped) {
    const VkResult mapResult =
        vkMapMemory(ctx.device, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped);
    if (mapResult != VK_SUCCESS) {
      vkFreeMemory(ctx.device, result.memory, ctx.allocationCallbacks);
      failVkCall(mapResult, "vkMapMemory", __FILE__, __LINE__);
    }
  }
  return result;
}

void freeResourceMemory(VkDevice device, VkDeviceMemory memory, const MemorySource& source) {
  if (source.pool)
    source.pool->free(source.range);
  else if (memory)
    vkFreeMemory(device, memory, source.callbacks);  // unmaps implicitly
}

}  // namespace spec::gpu

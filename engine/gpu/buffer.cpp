#include "engine/gpu/buffer.h"

#include <cstring>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/check.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"

namespace spec::gpu {
namespace {

void checkRange(const Buffer& buffer, VkDeviceSize size, VkDeviceSize offset, const char* what) {
  if (size == 0 || offset > buffer.size || size > buffer.size - offset)
    fail(what, "range [" + std::to_string(offset) + ", " + std::to_string(offset + size) +
                   ") is empty or outside the buffer of " + std::to_string(buffer.size) +
                   " bytes");
}

// Makes the results of every command submitted so far available to the host.
void waitForDeviceWrites(const Context& ctx, VkCommandPool pool) {
  submitAndWait(ctx, pool, [](VkCommandBuffer cmd) {
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
}

}  // namespace

Buffer createBuffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryDomain domain) {
  if (size == 0) fail("createBuffer", "size is 0");
  usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

  Buffer result;
  result.size = size;
  result.domain = domain;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  result.source.callbacks = ctx.allocationCallbacks;
  VK_CHECK(vkCreateBuffer(ctx.device, &info, ctx.allocationCallbacks, &result.buffer));
  try {
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(ctx.device, result.buffer, &requirements);
    const ResourceMemory memory =
        allocateResourceMemory(ctx, requirements, domain, domain != MemoryDomain::DeviceLocal);
    result.memory = memory.memory;
    result.source = memory.source;
    result.mapped = memory.mapped;
    VK_CHECK(vkBindBufferMemory(ctx.device, result.buffer, result.memory, memory.offset));
  } catch (...) {
    destroyBuffer(ctx.device, result);
    throw;
  }
  return result;
}

void destroyBuffer(VkDevice device, Buffer& buffer) {
  if (buffer.buffer) vkDestroyBuffer(device, buffer.buffer, buffer.source.callbacks);
  if (buffer.memory) freeResourceMemory(device, buffer.memory, buffer.source);
  buffer = {};
}

void uploadToBuffer(const Context& ctx, VkCommandPool pool, const Buffer& dst, const void* data,
                    VkDeviceSize size, VkDeviceSize offset) {
  checkRange(dst, size, offset, "uploadToBuffer");
  if (dst.domain == MemoryDomain::Upload) {
    // Coherent: host writes before a submission are visible to it.
    std::memcpy(static_cast<char*>(dst.mapped) + offset, data, size);
    return;
  }
  Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryDomain::Upload);
  ScopeExit freeStaging([&] { destroyBuffer(ctx.device, staging); });
  std::memcpy(staging.mapped, data, size);
  submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    // Earlier GPU work may still read (execution dependency) or write
    // (memory dependency) the destination range.
    bufferBarrier(cmd, dst.buffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, offset, size);
    const VkBufferCopy region{0, offset, size};
    vkCmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &region);
    // The later use is unknown here, so the copy is made visible to all of them.
    bufferBarrier(cmd, dst.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT, offset, size);
  });
}

void readBuffer(const Context& ctx, VkCommandPool pool, const Buffer& src, void* out,
                VkDeviceSize size, VkDeviceSize offset) {
  checkRange(src, size, offset, "readBuffer");
  if (src.domain != MemoryDomain::DeviceLocal) {
    waitForDeviceWrites(ctx, pool);
    invalidateBuffer(ctx.device, src);
    std::memcpy(out, static_cast<const char*>(src.mapped) + offset, size);
    return;
  }
  Buffer staging =
      createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryDomain::Readback);
  ScopeExit freeStaging([&] { destroyBuffer(ctx.device, staging); });
  submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    bufferBarrier(cmd, src.buffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                  VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT, offset, size);
    const VkBufferCopy region{offset, 0, size};
    vkCmdCopyBuffer(cmd, src.buffer, staging.buffer, 1, &region);
    bufferBarrier(cmd, staging.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
  });
  invalidateBuffer(ctx.device, staging);
  std::memcpy(out, staging.mapped, size);
}

void invalidateBuffer(VkDevice device, const Buffer& buffer) {
  // Offset 0 and VK_WHOLE_SIZE satisfy nonCoherentAtomSize alignment by definition.
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = buffer.memory;
  range.offset = 0;
  range.size = VK_WHOLE_SIZE;
  VK_CHECK(vkInvalidateMappedMemoryRanges(device, 1, &range));
}

}  // namespace spec::gpu

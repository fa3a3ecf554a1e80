#include "engine/gpu/memory_pool.h"

#include <algorithm>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/check.h"

namespace spec::gpu {
namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

std::string bytes(VkDeviceSize n) { return std::to_string(n) + " bytes"; }

}  // namespace

MemoryPool::MemoryPool(VkDevice device, const VkPhysicalDeviceProperties& properties,
                       const VkPhysicalDeviceMemoryProperties& memory,
                       const MemoryPoolOptions& options)
    : device_(device),
      granularity_(std::max<VkDeviceSize>(properties.limits.bufferImageGranularity, 1)),
      memory_(memory),
      options_(options) {
  if (options_.blockSize == 0) options_.blockSize = MemoryPoolOptions{}.blockSize;
  for (uint32_t t = 0; t < memory.memoryTypeCount; ++t)
    heapSizeOfType_[t] = memory.memoryHeaps[memory.memoryTypes[t].heapIndex].size;
}

MemoryPool::~MemoryPool() {
  for (Block& block : blocks_) releaseBlock(block);
}

bool MemoryPool::carve(Block& block, VkDeviceSize size, VkDeviceSize alignment,
                       VkDeviceSize& offset) {
  for (auto it = block.freeRanges.begin(); it != block.freeRanges.end(); ++it) {
    const VkDeviceSize start = it->first, end = it->first + it->second;
    const VkDeviceSize aligned = alignUp(start, alignment);
    if (aligned > end || end - aligned < size) continue;
    block.freeRanges.erase(it);
    if (aligned > start) block.freeRanges[start] = aligned - start;
    if (aligned + size < end) block.freeRanges[aligned + size] = end - (aligned + size);
    offset = aligned;
    return true;
  }
  return false;
}

uint32_t MemoryPool::newBlock(uint32_t type, VkDeviceSize needed) {
  const bool dedicated = needed > options_.blockSize;
  VkDeviceSize size = dedicated ? needed : options_.blockSize;
  if (options_.budget != 0) {
    const VkDeviceSize left =
        options_.budget > stats_.blockBytes ? options_.budget - stats_.blockBytes : 0;
    if (needed > left)
      fail("device memory",
           bytes(needed) + " more would exceed the budget of " + bytes(options_.budget) + " (" +
               bytes(stats_.blockBytes) + " held in " + std::to_string(stats_.liveBlocks) +
               " blocks): VK_ERROR_OUT_OF_DEVICE_MEMORY");
    // A quarter of the budget at most per block, so that one memory type
    // (device-local, say) does not take all of it from another (upload).
    size = std::min({size, std::max(needed, options_.budget / 4), left});
  }
  if (needed > heapSizeOfType_[type])
    fail("device memory", bytes(needed) + " exceed the whole memory heap of type " +
                              std::to_string(type) + " (" + bytes(heapSizeOfType_[type]) +
                              "): VK_ERROR_OUT_OF_DEVICE_MEMORY");
  size = std::min(size, heapSizeOfType_[type]);

  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.memoryTypeIndex = type;
  info.allocationSize = size;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkResult result = vkAllocateMemory(device_, &info, options_.allocationCallbacks, &memory);
  ++stats_.allocateCalls;
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY && size > needed) {
    info.allocationSize = size = needed;  // the device may still have room for what is needed
    result = vkAllocateMemory(device_, &info, options_.allocationCallbacks, &memory);
    ++stats_.allocateCalls;
  }
  if (result != VK_SUCCESS)
    fail("device memory", "vkAllocateMemory of a block of " + bytes(size) + " (memory type " +
                              std::to_string(type) + ") failed with " + vkResultString(result));

  Block block;
  block.memory = memory;
  block.size = size;
  block.type = type;
  block.dedicated = dedicated;
  block.freeRanges[0] = size;
  ++stats_.liveBlocks;
  stats_.blockBytes += size;
  for (uint32_t i = 0; i < blocks_.size(); ++i)
    if (!blocks_[i].memory) {
      blocks_[i] = std::move(block);
      return i;
    }
  blocks_.push_back(std::move(block));
  return uint32_t(blocks_.size() - 1);
}

MemoryRange MemoryPool::allocate(const VkMemoryRequirements& requirements, uint32_t type,
                                 bool mapped) {
  const VkDeviceSize alignment = std::max(requirements.alignment, granularity_);
  const VkDeviceSize size = alignUp(std::max<VkDeviceSize>(requirements.size, 1), granularity_);
  uint32_t index = UINT32_MAX;
  VkDeviceSize offset = 0;
  for (uint32_t i = 0; i < blocks_.size() && index == UINT32_MAX; ++i)
    if (blocks_[i].memory && blocks_[i].type == type && !blocks_[i].dedicated &&
        carve(blocks_[i], size, alignment, offset))
      index = i;
  if (index == UINT32_MAX) {
    index = newBlock(type, size);
    carve(blocks_[index], size, alignment, offset);  // offset 0 of a fresh block
  }
  Block& block = blocks_[index];
  if (mapped && !block.mapped) {
    const VkResult result = vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped);
    if (result != VK_SUCCESS) {
      free({block.memory, offset, size, nullptr, index});
      fail("device memory", "vkMapMemory of a block of " + bytes(block.size) + " failed with " +
                                vkResultString(result));
    }
  }
  stats_.usedBytes += size;
  MemoryRange range{block.memory, offset, size, nullptr, index};
  if (mapped) range.mapped = static_cast<char*>(block.mapped) + offset;
  return range;
}

void MemoryPool::free(const MemoryRange& range) {
  if (range.block >= blocks_.size() || !blocks_[range.block].memory) return;
  Block& block = blocks_[range.block];
  stats_.usedBytes -= std::min(stats_.usedBytes, range.size);
  auto next = block.freeRanges.emplace(range.offset, range.size).first;
  if (auto after = std::next(next); after != block.freeRanges.end() &&
                                    next->first + next->second == after->first) {
    next->second += after->second;
    block.freeRanges.erase(after);
  }
  if (next != block.freeRanges.begin()) {
    auto before = std::prev(next);
    if (before->first + before->second == next->first) {
      before->second += next->second;
      block.freeRanges.erase(next);
    }
  }
  const bool empty = block.freeRanges.size() == 1 && block.freeRanges.begin()->second == block.size;
  if (empty && block.dedicated) releaseBlock(block);
}

void MemoryPool::releaseBlock(Block& block) {
  if (!block.memory) return;
  vkFreeMemory(device_, block.memory, options_.allocationCallbacks);  // unmaps implicitly
  --stats_.liveBlocks;
  stats_.blockBytes -= block.size;
  block = Block{};
}

MemoryPoolStats MemoryPool::stats() const { return stats_; }

}  // namespace spec::gpu

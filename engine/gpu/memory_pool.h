#pragma once
// Device memory in a few large blocks, sub-allocated: one block list per
// memory type, first fit over each block's free ranges. Every range starts at
// a multiple of max(alignment, bufferImageGranularity) and its size is rounded
// up to that granularity, so a buffer and an optimal-tiling image never share
// a granularity page and no per-range "linear or optimal" bookkeeping is
// needed. A request larger than the block size gets a block of its own,
// returned to the device when it is freed; other blocks stay until the pool is
// destroyed (they are reused first-fit). An optional budget caps the bytes the
// pool asks vkAllocateMemory for in all.
//
// Threading: none; the owner synchronizes (a host-API context is used by one
// thread at a time).
#include <cstdint>
#include <map>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct MemoryPoolOptions {
  VkDeviceSize blockSize = VkDeviceSize(64) << 20;
  VkDeviceSize budget = 0;  // bytes of device memory in all blocks; 0: no limit
  const VkAllocationCallbacks* allocationCallbacks = nullptr;  // for vkAllocate/FreeMemory
};

// One sub-allocation. `memory` belongs to the pool's block; `mapped` is the
// range's first byte when the block is host-visible and was asked mapped.
struct MemoryRange {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;  // as rounded by the pool
  void* mapped = nullptr;
  uint32_t block = UINT32_MAX;
};

struct MemoryPoolStats {
  uint32_t allocateCalls = 0;  // vkAllocateMemory calls made so far (blocks ever made)
  uint32_t liveBlocks = 0;     // blocks held now
  VkDeviceSize blockBytes = 0; // bytes held in blocks now
  VkDeviceSize usedBytes = 0;  // bytes of those handed out now
};

class MemoryPool {
 public:
  MemoryPool(VkDevice device, const VkPhysicalDeviceProperties& properties,
             const VkPhysicalDeviceMemoryProperties& memory, const MemoryPoolOptions& options);
  ~MemoryPool();  // frees every block (ranges still handed out become invalid)
  MemoryPool(const MemoryPool&) = delete;
  MemoryPool& operator=(const MemoryPool&) = delete;

  // A range of memory type `type` fitting `requirements`. Throws spec::Error
  // naming the size when the budget or the device refuses (its message then
  // contains VK_ERROR_OUT_OF_DEVICE_MEMORY).
  MemoryRange allocate(const VkMemoryRequirements& requirements, uint32_t type, bool mapped);
  void free(const MemoryRange& range);

  MemoryPoolStats stats() const;

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    uint32_t type = 0;
    bool dedicated = false;  // larger than blockSize: returned when empty
    void* mapped = nullptr;
    std::map<VkDeviceSize, VkDeviceSize> freeRanges;  // offset -> size, disjoint, merged
  };

  bool carve(Block& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset);
  uint32_t newBlock(uint32_t type, VkDeviceSize needed);
  void releaseBlock(Block& block);

  VkDevice device_;
  VkDeviceSize granularity_;
  VkDeviceSize heapSizeOfType_[VK_MAX_MEMORY_TYPES]{};
  VkPhysicalDeviceMemoryProperties memory_;
  MemoryPoolOptions options_;
  std::vector<Block> blocks_;  // a released block keeps its slot (memory null)
  MemoryPoolStats stats_;
};

}  // namespace spec::gpu

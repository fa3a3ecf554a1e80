// MemoryPool: ranges aligned to the resource's alignment and to
// bufferImageGranularity, freed ranges reused and merged, oversize requests in
// blocks of their own, the budget refused with the size, and buffers and
// images from a pool that work (a copy through sub-allocated buffers).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/gpu/memory_pool.h"
#include "tests/support/gpu_test.h"

namespace spec::gpu {
namespace {

class MemoryPoolTest : public spec::testing::GpuTest {
 protected:
  std::unique_ptr<MemoryPool> pool(VkDeviceSize blockSize, VkDeviceSize budget = 0) {
    MemoryPoolOptions options;
    options.blockSize = blockSize;
    options.budget = budget;
    return std::make_unique<MemoryPool>(device(), ctx().properties, ctx().memoryProperties,
                                        options);
  }
  // Any memory type the device has (the pool does not care which).
  static constexpr uint32_t kType = 0;
};

TEST_F(MemoryPoolTest, RangesAreAlignedDisjointAndReused) {
  auto owned = pool(1 << 20);
  MemoryPool& p = *owned;
  const VkDeviceSize granularity =
      std::max<VkDeviceSize>(ctx().properties.limits.bufferImageGranularity, 1);
  std::vector<MemoryRange> ranges;
  for (VkDeviceSize alignment : {1, 16, 256, 4096, 1, 64}) {
    ranges.push_back(p.allocate({100, alignment, ~0u}, kType, false));
    EXPECT_EQ(ranges.back().offset % alignment, 0u);
    EXPECT_EQ(ranges.back().offset % granularity, 0u);
    EXPECT_GE(ranges.back().size, 100u);
  }
  for (size_t i = 0; i < ranges.size(); ++i)
    for (size_t j = i + 1; j < ranges.size(); ++j)
      EXPECT_TRUE(ranges[i].offset + ranges[i].size <= ranges[j].offset ||
                  ranges[j].offset + ranges[j].size <= ranges[i].offset)
          << i << " and " << j << " overlap";
  EXPECT_EQ(p.stats().allocateCalls, 1u);
  EXPECT_EQ(p.stats().liveBlocks, 1u);
  // Freed neighbours merge: the whole block is one range again.
  for (const MemoryRange& r : ranges) p.free(r);
  EXPECT_EQ(p.stats().usedBytes, 0u);
  const MemoryRange whole = p.allocate({1 << 20, 1, ~0u}, kType, false);
  EXPECT_EQ(whole.offset, 0u);
  EXPECT_EQ(p.stats().allocateCalls, 1u) << "the freed block was reused";
  p.free(whole);
}

TEST_F(MemoryPoolTest, OversizeRequestsGetTheirOwnBlockReturnedWhenFreed) {
  auto owned = pool(4096);
  MemoryPool& p = *owned;
  const MemoryRange small = p.allocate({64, 16, ~0u}, kType, false);
  const MemoryRange big = p.allocate({3 * 4096, 16, ~0u}, kType, false);
  EXPECT_NE(big.memory, small.memory);
  EXPECT_EQ(p.stats().liveBlocks, 2u);
  p.free(big);
  EXPECT_EQ(p.stats().liveBlocks, 1u);
  p.free(small);
  EXPECT_EQ(p.stats().liveBlocks, 1u) << "ordinary blocks stay until the pool goes";
}

TEST_F(MemoryPoolTest, TheBudgetIsRefusedWithTheSize) {
  auto owned = pool(1 << 20, 64 << 10);
  MemoryPool& p = *owned;
  const MemoryRange fits = p.allocate({32 << 10, 16, ~0u}, kType, false);
  try {
    (void)p.allocate({1 << 20, 16, ~0u}, kType, false);
    FAIL() << "a request over the budget was granted";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("1048576 bytes"), std::string::npos) << message;
    EXPECT_NE(message.find("budget of 65536 bytes"), std::string::npos) << message;
    EXPECT_NE(message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << message;
  }
  EXPECT_LE(p.stats().blockBytes, VkDeviceSize(64 << 10));
  p.free(fits);
}

TEST_F(MemoryPoolTest, BuffersAndImagesFromAPoolWork) {
  auto owned = pool(1 << 20);
  MemoryPool& p = *owned;
  Context& c = ctx();
  c.memoryPool = &p;
  const std::vector<uint32_t> data = {1, 2, 3, 4, 5, 6, 7, 8};
  Buffer device = createBuffer(c, 32, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::DeviceLocal);
  Buffer upload = createBuffer(c, 32, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::Upload);
  Image image = createImage2D(c, {8, 8}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT);
  EXPECT_EQ(device.source.pool, &p);
  EXPECT_NE(upload.mapped, nullptr);
  uploadToBuffer(c, commandPool(), device, data.data(), 32);
  std::vector<uint32_t> back(8);
  readBuffer(c, commandPool(), device, back.data(), 32);
  EXPECT_EQ(back, data);
  destroyImage(c.device, image);
  destroyBuffer(c.device, upload);
  destroyBuffer(c.device, device);
  c.memoryPool = nullptr;
  EXPECT_EQ(p.stats().usedBytes, 0u);
}

}  // namespace
}  // namespace spec::gpu

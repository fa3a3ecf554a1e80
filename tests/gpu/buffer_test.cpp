// Buffer round trips in every memory domain, and range errors.
#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "tests/support/gpu_test.h"

namespace spec::gpu {
namespace {

class BufferTest : public spec::testing::GpuTest,
                   public ::testing::WithParamInterface<MemoryDomain> {};

TEST_P(BufferTest, UploadThenReadBackIsIdentical) {
  constexpr size_t kCount = 1000;
  std::vector<uint32_t> values(kCount);
  std::iota(values.begin(), values.end(), 0x1000u);
  Buffer buffer = createBuffer(ctx(), kCount * sizeof(uint32_t),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, GetParam());
  EXPECT_EQ(buffer.mapped != nullptr, GetParam() != MemoryDomain::DeviceLocal);

  uploadToBuffer(ctx(), commandPool(), buffer, values.data(), kCount * sizeof(uint32_t));
  std::vector<uint32_t> back(kCount, 0);
  readBuffer(ctx(), commandPool(), buffer, back.data(), kCount * sizeof(uint32_t));
  EXPECT_EQ(back, values);

  // A sub-range at an offset touches only that range.
  const uint32_t patch[3] = {7, 8, 9};
  uploadToBuffer(ctx(), commandPool(), buffer, patch, sizeof(patch), 100 * sizeof(uint32_t));
  readBuffer(ctx(), commandPool(), buffer, back.data(), kCount * sizeof(uint32_t));
  values[100] = 7;
  values[101] = 8;
  values[102] = 9;
  EXPECT_EQ(back, values);
  uint32_t one = 0;
  readBuffer(ctx(), commandPool(), buffer, &one, sizeof(one), 101 * sizeof(uint32_t));
  EXPECT_EQ(one, 8u);
  destroyBuffer(device(), buffer);
}

INSTANTIATE_TEST_SUITE_P(Domains, BufferTest,
                         ::testing::Values(MemoryDomain::DeviceLocal, MemoryDomain::Upload,
                                           MemoryDomain::Readback),
                         [](const auto& info) {
                           return std::string(memoryDomainName(info.param));
                         });

using BufferErrors = spec::testing::GpuTest;

TEST_F(BufferErrors, BadSizesAndRangesAreClearErrors) {
  EXPECT_THROW(createBuffer(ctx(), 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::Upload),
               spec::Error);
  Buffer buffer = createBuffer(ctx(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               MemoryDomain::DeviceLocal);
  std::vector<uint8_t> bytes(128);
  EXPECT_THROW(uploadToBuffer(ctx(), commandPool(), buffer, bytes.data(), 65), spec::Error);
  EXPECT_THROW(uploadToBuffer(ctx(), commandPool(), buffer, bytes.data(), 8, 60), spec::Error);
  EXPECT_THROW(readBuffer(ctx(), commandPool(), buffer, bytes.data(), 0), spec::Error);
  try {
    readBuffer(ctx(), commandPool(), buffer, bytes.data(), 16, 56);
    ADD_FAILURE() << "out-of-range read accepted";
  } catch (const spec::Error& e) {
    EXPECT_STREQ(e.what(), "readBuffer: range [56, 72) is empty or outside the buffer of 64 bytes");
  }
  destroyBuffer(device(), buffer);
}

}  // namespace
}  // namespace spec::gpu

// A compute dispatch of shaders/fill_buffer.comp writes the known values,
// through every helper a compute pass uses: shader module, descriptors,
// pipeline layout with push constants, compute pipeline and a barrier.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/shader_module.h"
#include "engine/gpu/timestamps.h"
#include "fill_buffer_comp.spv.h"
#include "tests/support/gpu_test.h"

namespace spec::gpu {
namespace {

struct FillParams {  // matches `Params` in fill_buffer.comp
  uint32_t count;
  uint32_t scale;
  uint32_t offset;
};

constexpr uint32_t kSentinel = 0xdeadbeef;

// The fill pipeline and its resources, destroyed in one place.
class ComputeTest : public spec::testing::GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    shader_ = createShaderModule(device(), spv_fill_buffer_comp);
    const DescriptorBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                                    VK_SHADER_STAGE_COMPUTE_BIT};
    setLayout_ = createDescriptorSetLayout(device(), {&binding, 1});
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(FillParams)};
    layout_ = createPipelineLayout(device(), {&setLayout_, 1}, {&push, 1});
    pipeline_ = createComputePipeline(device(), layout_, shader_);
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
    pool_ = createDescriptorPool(device(), 1, {&size, 1});
    set_ = allocateDescriptorSet(device(), pool_, setLayout_);
  }
  void TearDown() override {
    if (!device()) return GpuTest::TearDown();  // SetUp failed before creating anything
    vkDestroyDescriptorPool(device(), pool_, nullptr);
    vkDestroyPipeline(device(), pipeline_, nullptr);
    vkDestroyPipelineLayout(device(), layout_, nullptr);
    vkDestroyDescriptorSetLayout(device(), setLayout_, nullptr);
    vkDestroyShaderModule(device(), shader_, nullptr);
    GpuTest::TearDown();
  }

  void recordFill(VkCommandBuffer cmd, const FillParams& params) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0,
                            nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
    vkCmdDispatch(cmd, (params.count + 63) / 64, 1, 1);
  }

  VkShaderModule shader_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

TEST_F(ComputeTest, FillBufferWritesTheKnownValues) {
  constexpr uint32_t kSize = 1024;
  const FillParams params{1000, 3, 7};  // not a multiple of 64: the tail stays untouched
  std::vector<uint32_t> values(kSize, kSentinel);
  Buffer buffer = createBuffer(ctx(), kSize * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               MemoryDomain::DeviceLocal);
  uploadToBuffer(ctx(), commandPool(), buffer, values.data(), kSize * sizeof(uint32_t));
  DescriptorWriter(set_)
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer.buffer)
      .update(device());

  submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) { recordFill(cmd, params); });
  readBuffer(ctx(), commandPool(), buffer, values.data(), kSize * sizeof(uint32_t));
  for (uint32_t i = 0; i < kSize; ++i) {
    const uint32_t expected = i < params.count ? i * params.scale + params.offset : kSentinel;
    ASSERT_EQ(values[i], expected) << "at " << i;
  }
  destroyBuffer(device(), buffer);
}

TEST_F(ComputeTest, TimestampsGiveNonNegativeDurationsPerPass) {
  constexpr uint32_t kCount = 1 << 16;
  Buffer buffer = createBuffer(ctx(), kCount * sizeof(uint32_t),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::Readback);
  DescriptorWriter(set_)
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer.buffer)
      .update(device());
  TimestampQueries queries = createTimestampQueries(ctx(), 2);
  EXPECT_THROW(createTimestampQueries(ctx(), 0), spec::Error);

  FrameCommands frame = createFrameCommands(device(), ctx().queueFamily);
  for (int repeat = 0; repeat < 2; ++repeat) {  // reuses the frame's command buffer
    VkCommandBuffer cmd = beginFrame(device(), frame);
    resetTimestamps(cmd, queries);
    const uint32_t first = beginPass(cmd, queries, "fill");
    recordFill(cmd, {kCount, 1, 0});
    endPass(cmd, queries, first);
    // The second pass overwrites what the first wrote: write-after-write.
    bufferBarrier(cmd, buffer.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    const uint32_t second = beginPass(cmd, queries, "refill");
    recordFill(cmd, {kCount, 2, 1});
    endPass(cmd, queries, second);
    EXPECT_THROW(beginPass(cmd, queries, "one too many"), spec::Error);
    EXPECT_THROW(endPass(cmd, queries, second), spec::Error);  // already ended
    bufferBarrier(cmd, buffer.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                  VK_ACCESS_2_HOST_READ_BIT);
    submitFrame(ctx().queue, frame);
    waitFrame(device(), frame);

    const std::vector<PassTime> times = readTimestamps(device(), queries);
    ASSERT_EQ(times.size(), 2u);
    EXPECT_EQ(times[0].name, "fill");
    EXPECT_EQ(times[1].name, "refill");
    for (const PassTime& t : times) {
      EXPECT_GE(t.milliseconds, 0.0) << t.name;
      EXPECT_LT(t.milliseconds, 10'000.0) << t.name;  // a wrapped or garbage value would be huge
    }
    invalidateBuffer(device(), buffer);
    const auto* values = static_cast<const uint32_t*>(buffer.mapped);
    EXPECT_EQ(values[kCount - 1], (kCount - 1) * 2 + 1);
  }
  destroyFrameCommands(device(), frame);
  destroyTimestampQueries(device(), queries);
  destroyBuffer(device(), buffer);
}

TEST_F(ComputeTest, SynchronizationValidationCatchesAMissingBarrier) {
  Buffer buffer = createBuffer(ctx(), 64 * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               MemoryDomain::DeviceLocal);
  DescriptorWriter(set_)
      .buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffer.buffer)
      .update(device());
  submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    // The shader's storage write, then a transfer write with no barrier between.
    // (Layer 1.3.239 did not flag two back-to-back dispatches writing the same
    // buffer: do not rely on it for compute-to-compute hazards.)
    recordFill(cmd, {64, 1, 0});
    vkCmdFillBuffer(cmd, buffer.buffer, 0, VK_WHOLE_SIZE, 2);
  });
  const std::vector<ValidationMessage> messages = validationMessages(ctx());
  bool hazard = false;
  for (const ValidationMessage& m : messages)
    hazard = hazard || m.text.find("SYNC-HAZARD-WRITE-AFTER-WRITE") != std::string::npos;
  EXPECT_TRUE(hazard) << messages.size() << " messages";
  clearValidationMessages(ctx());  // expected
  destroyBuffer(device(), buffer);
}

TEST(Timestamps, ElapsedTimeSurvivesACounterWrap) {
  const uint64_t mask36 = (1ull << 36) - 1;  // timestampValidBits = 36
  EXPECT_DOUBLE_EQ(elapsedMilliseconds(mask36 - 9, 6, mask36, 1.0), 16e-6);
  EXPECT_DOUBLE_EQ(elapsedMilliseconds(1000, 3'000'000, ~0ull, 2.0), 5.998);
}

TEST_F(ComputeTest, MalformedShaderCodeIsAClearError) {
  const uint32_t notSpirv[2] = {0x12345678, 0};
  EXPECT_THROW(createShaderModule(device(), notSpirv), spec::Error);
  EXPECT_THROW(createShaderModule(device(), spv_fill_buffer_comp, 6), spec::Error);
  EXPECT_THROW(createShaderModule(device(), nullptr, 0), spec::Error);
}

}  // namespace
}  // namespace spec::gpu

// Context creation: validation on and silent, device selection errors, and the
// proof that the validation check can fail (an invalid call and a leak are seen).
#include <cstdlib>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/check.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/device_selection.h"
#include "engine/gpu/image.h"
#include "tests/support/gpu_test.h"

namespace spec::gpu {
namespace {

using ContextTest = spec::testing::GpuTest;

TEST_F(ContextTest, StartsWithValidationOnAndNoMessage) {
  ASSERT_NE(ctx().device, VK_NULL_HANDLE);
  ASSERT_NE(ctx().queue, VK_NULL_HANDLE);
  EXPECT_NE(ctx().validationLog, nullptr);
  EXPECT_NE(ctx().debugMessenger, VK_NULL_HANDLE);
  EXPECT_TRUE(ctx().ownsDevice);
  EXPECT_GE(ctx().properties.apiVersion, VK_API_VERSION_1_3);
  EXPECT_GT(ctx().timestampValidBits, 0u);
  EXPECT_EQ(validationMessageCount(ctx()), 0u);
}

// Records a transition *to* UNDEFINED, which is invalid
// (VUID-VkImageMemoryBarrier2-newLayout-01198), harmless and deterministic: it
// is only recorded, never submitted.
void recordInvalidBarrier(const Context& ctx, VkCommandPool pool) {
  Image image = createImage2D(ctx, {8, 8}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT);
  VkCommandBuffer cmd = allocateCommandBuffer(ctx.device, pool);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
  imageBarrier(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
               VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_READ_BIT);
  VK_CHECK(vkEndCommandBuffer(cmd));
  vkFreeCommandBuffers(ctx.device, pool, 1, &cmd);
  destroyImage(ctx.device, image);
}

TEST_F(ContextTest, InvalidBarrierIsCaughtByTheValidationCallback) {
  recordInvalidBarrier(ctx(), commandPool());
  const std::vector<ValidationMessage> messages = validationMessages(ctx());
  ASSERT_FALSE(messages.empty());
  bool named = false;
  for (const ValidationMessage& m : messages)
    named = named || m.text.find("01198") != std::string::npos;
  EXPECT_TRUE(named) << "first message: " << messages.front().text;
  clearValidationMessages(ctx());  // expected: the fixture must not fail on them
}

TEST_F(ContextTest, FixtureCheckFailsOnAValidationMessage) {
  recordInvalidBarrier(ctx(), commandPool());
  // EXPECT_NONFATAL_FAILURE's statement may not use locals or members.
  static const Context* current;
  current = &ctx();
  EXPECT_NONFATAL_FAILURE(spec::testing::expectNoValidationMessages(*current), "01198");
  EXPECT_EQ(validationMessageCount(ctx()), 0u);  // the check clears what it reported
}

// The device is asked only for what the passes use (the whole suite runs on a
// device created this way, under validation), and the format features they
// rely on are checked.
TEST_F(ContextTest, AsksOnlyForUsedFeaturesAndChecksFormats) {
  EnabledFeatures enabled;
  chooseFeatures(ctx().physicalDevice, enabled);
  const VkPhysicalDeviceFeatures& core = enabled.features2.features;
  EXPECT_FALSE(core.vertexPipelineStoresAndAtomics);
  EXPECT_FALSE(core.fragmentStoresAndAtomics);
  EXPECT_FALSE(core.multiDrawIndirect);
  EXPECT_TRUE(core.drawIndirectFirstInstance);
  EXPECT_TRUE(enabled.vulkan13.synchronization2 && enabled.vulkan13.dynamicRendering);
  EXPECT_EQ(missingFormatFeature(ctx().physicalDevice), "");
  uint32_t family = 0;
  EXPECT_EQ(unsuitableReason(ctx().physicalDevice, &family), "");
}

TEST(ContextErrors, LeakedObjectIsReportedAtDestruction) {
  Context ctx = createContext({.validation = true});
  Buffer leaked = createBuffer(ctx, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryDomain::Upload);
  (void)leaked;
  destroyContext(ctx);
  EXPECT_GT(validationMessageCount(ctx), 0u);
}

TEST(ContextErrors, BadDeviceIndexIsAClearError) {
  try {
    Context ctx = createContext({.validation = true, .deviceIndex = 99});
    destroyContext(ctx);
    FAIL() << "device index 99 was accepted";
  } catch (const spec::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("ContextOptions::deviceIndex"), std::string::npos) << message;
    EXPECT_NE(message.find("99 is out of range"), std::string::npos) << message;
  }
}

TEST(ContextErrors, MalformedDeviceEnvironmentIsAClearError) {
  ASSERT_EQ(setenv("SPECULAR_DEVICE", "first", 1), 0);
  try {
    Context ctx = createContext({});
    destroyContext(ctx);
    ADD_FAILURE() << "SPECULAR_DEVICE=first was accepted";
  } catch (const spec::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "SPECULAR_DEVICE: 'first' is not a device index (0, 1, ...)");
  }
  unsetenv("SPECULAR_DEVICE");
}

TEST(ContextErrors, MissingValidationLayerIsAClearError) {
  // The loader looks for explicit layers only in VK_LAYER_PATH when it is set.
  ASSERT_EQ(setenv("VK_LAYER_PATH", "/nonexistent-specular-layers", 1), 0);
  try {
    Context ctx = createContext({.validation = true});
    destroyContext(ctx);
    ADD_FAILURE() << "validation without the layer was accepted";
  } catch (const spec::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "VK_LAYER_KHRONOS_validation: validation was requested but the layer is not "
              "installed (Debian: vulkan-validationlayers)");
  }
  unsetenv("VK_LAYER_PATH");
}

TEST(ContextErrors, DeviceEnvironmentSelectsTheDevice) {
  ASSERT_EQ(setenv("SPECULAR_DEVICE", "0", 1), 0);
  Context ctx = createContext({});
  unsetenv("SPECULAR_DEVICE");
  EXPECT_EQ(ctx.deviceIndex, 0u);
  EXPECT_EQ(ctx.validationLog, nullptr);
  destroyContext(ctx);
}

TEST(ContextErrors, WrappedHostDeviceIsNotOwned) {
  Context host = createContext({.validation = true});
  Context wrapped = wrapExternalContext(host.instance, host.physicalDevice, host.device,
                                        host.queue, host.queueFamily);
  EXPECT_FALSE(wrapped.ownsDevice);
  EXPECT_EQ(wrapped.timestampValidBits, host.timestampValidBits);
  EXPECT_EQ(wrapped.memoryProperties.memoryTypeCount, host.memoryProperties.memoryTypeCount);
  destroyContext(wrapped);  // must leave the host's device alive
  EXPECT_NE(host.device, VK_NULL_HANDLE);
  VkFence fence = createFence(host.device);  // still usable
  vkDestroyFence(host.device, fence, nullptr);
  destroyContext(host);
  EXPECT_EQ(validationMessageCount(host), 0u);
  EXPECT_THROW(wrapExternalContext(VK_NULL_HANDLE, VK_NULL_HANDLE, VK_NULL_HANDLE,
                                   VK_NULL_HANDLE, 0),
               spec::Error);
}

TEST(Check, NamesTheCallFileLineAndResult) {
  try {
    VK_CHECK(VK_ERROR_DEVICE_LOST);
    FAIL() << "VK_CHECK did not throw";
  } catch (const spec::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("context_test.cpp:"), std::string::npos) << message;
    EXPECT_NE(message.find("VK_ERROR_DEVICE_LOST failed with VK_ERROR_DEVICE_LOST"),
              std::string::npos)
        << message;
  }
  EXPECT_NO_THROW(VK_CHECK(VK_SUCCESS));
  EXPECT_NO_THROW(VK_CHECK(VK_TIMEOUT));  // not an error code: handled by callers
  EXPECT_EQ(vkResultString(VK_ERROR_OUT_OF_DEVICE_MEMORY), "VK_ERROR_OUT_OF_DEVICE_MEMORY");
  EXPECT_EQ(vkResultString(VkResult(-123456)), "VkResult(-123456)");
}

}  // namespace
}  // namespace spec::gpu

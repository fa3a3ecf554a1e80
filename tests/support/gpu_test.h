#pragma once
// The fixture of every Vulkan test: a Context with the validation layer and its
// synchronization checks on (on lavapipe, through the VK_ICD_FILENAMES that
// ctest sets), a command pool, and a check at teardown that FAILS the test if
// the layer reported any warning or error, each of them printed. Objects the
// test forgets to destroy are reported by the layer at device destruction, so
// a leak fails the test too.
//
// ctest runs each test in its own process, so one context per test costs the
// same as one per suite and keeps each test's messages its own.
#include <string>

#include <gtest/gtest.h>
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/context.h"

namespace spec::testing {

// Fails the current test with every validation message of `ctx` so far, each
// printed, then clears them. GpuTest's TearDown calls it; a test may call it
// earlier to pin a message to a step.
void expectNoValidationMessages(const gpu::Context& ctx);

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  const gpu::Context& ctx() const { return ctx_; }
  gpu::Context& ctx() { return ctx_; }
  VkDevice device() const { return ctx_.device; }
  VkCommandPool commandPool() const { return pool_; }

 private:
  gpu::Context ctx_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

}  // namespace spec::testing

#include "tests/support/gpu_test.h"

#include "engine/gpu/commands.h"

namespace spec::testing {

void GpuTest::SetUp() {
  ctx_ = gpu::createContext({.validation = true, .synchronizationValidation = true});
  pool_ = gpu::createCommandPool(ctx_.device, ctx_.queueFamily);
}

void GpuTest::TearDown() {
  if (pool_) vkDestroyCommandPool(ctx_.device, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
  // Destroying the device reports the objects the test leaked.
  gpu::destroyContext(ctx_);
  expectNoValidationMessages(ctx_);
}

void expectNoValidationMessages(const gpu::Context& ctx) {
  const std::vector<gpu::ValidationMessage> messages = gpu::validationMessages(ctx);
  for (const gpu::ValidationMessage& message : messages) {
    const char* severity =
        message.severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning";
    ADD_FAILURE() << "validation " << severity << ": " << message.text;
  }
  gpu::clearValidationMessages(ctx);
}

}  // namespace spec::testing

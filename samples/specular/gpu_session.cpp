#include "samples/specular/gpu_session.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"

namespace spec::cli {
namespace {

gpu::ContextOptions contextOptions(const Arguments& args) {
  gpu::ContextOptions options;
  // The same checks as the tests run under: the layer with synchronization validation.
  options.validation = args.has("--validate");
  options.synchronizationValidation = options.validation;
  if (auto device = args.integer("--device", 0, 64)) options.deviceIndex = int(*device);
  options.deviceIndexName = "--device";
  return options;
}

}  // namespace

GpuSession::GpuSession(const Arguments& args) : ctx_(gpu::createContext(contextOptions(args))) {
  pool_ = gpu::createCommandPool(ctx_.device, ctx_.queueFamily);
}

GpuSession::~GpuSession() {
  if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(ctx_.device, pool_, nullptr);
  gpu::destroyContext(ctx_);
}

void GpuSession::finish() const {
  const size_t messages = gpu::validationMessageCount(ctx_);
  if (messages > 0) fail("--validate", std::to_string(messages) + " validation message(s) reported (see above)");
}

}  // namespace spec::cli

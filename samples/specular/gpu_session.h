#pragma once
// The Vulkan context and command pool a command runs on, from --validate and
// --device, torn down in order. finish() reports validation messages as an error,
// so `--validate` makes any message fail the command.
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/context.h"
#include "samples/specular/arguments.h"

namespace spec::cli {

class GpuSession {
 public:
  explicit GpuSession(const Arguments& args);
  ~GpuSession();
  GpuSession(const GpuSession&) = delete;
  GpuSession& operator=(const GpuSession&) = delete;

  const gpu::Context& context() const { return ctx_; }
  VkCommandPool pool() const { return pool_; }
  // Throws spec::Error naming --validate if the layer reported anything.
  void finish() const;

 private:
  gpu::Context ctx_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

}  // namespace spec::cli

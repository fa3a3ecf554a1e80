#pragma once
// Runs a cleanup when the scope ends, on every path: for the temporaries of
// transfers (staging buffers, fences) that must not leak when a call throws.
#include <utility>

namespace spec::gpu {

template <class Cleanup>
class ScopeExit {
 public:
  explicit ScopeExit(Cleanup cleanup) : cleanup_(std::move(cleanup)) {}
  ~ScopeExit() { cleanup_(); }
  ScopeExit(const ScopeExit&) = delete;
  ScopeExit& operator=(const ScopeExit&) = delete;

 private:
  Cleanup cleanup_;
};

}  // namespace spec::gpu

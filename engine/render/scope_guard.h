#pragma once
// Runs a cleanup unless dismissed: releases what a create function built so
// far when a later step throws.
#include <functional>
#include <utility>

namespace spec::render {

class ScopeGuard {
 public:
  explicit ScopeGuard(std::function<void()> cleanup) : cleanup_(std::move(cleanup)) {}
  ~ScopeGuard() {
    if (cleanup_) cleanup_();
  }
  ScopeGuard(const ScopeGuard&) = delete;
  ScopeGuard& operator=(const ScopeGuard&) = delete;
  void dismiss() { cleanup_ = nullptr; }

 private:
  std::function<void()> cleanup_;
};

}  // namespace spec::render

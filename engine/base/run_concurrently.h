#pragma once
// Runs independent tasks at once, one thread each beside the caller's, and
// returns when all have finished; the first exception (in task order) is
// rethrown. For work that a single call would otherwise do in turn, such as
// compiling pipelines (a driver compiling shaders on the CPU, lavapipe's
// LLVM, takes a core per pipeline).
#include <exception>
#include <functional>
#include <system_error>
#include <thread>
#include <vector>

namespace spec {

inline void runConcurrently(const std::vector<std::function<void()>>& tasks) {
  if (tasks.empty()) return;
  std::vector<std::exception_ptr> errors(tasks.size());
  auto run = [&](size_t i) {
    try {
      tasks[i]();
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(tasks.size() - 1);
  for (size_t i = 1; i < tasks.size(); ++i) {
    try {
      threads.emplace_back(run, i);
    } catch (const std::system_error&) {  // no thread to be had: in turn, then
      run(i);
    }
  }
  run(0);
  for (std::thread& thread : threads) thread.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

}  // namespace spec

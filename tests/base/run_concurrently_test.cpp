#include "engine/base/run_concurrently.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace spec {
namespace {

TEST(RunConcurrently, EveryTaskHasRunWhenItReturns) {
  std::atomic<int> done{0};
  std::vector<std::function<void()>> tasks;
  for (int i = 0; i < 5; ++i)
    tasks.push_back([&done] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++done;
    });
  runConcurrently(tasks);
  EXPECT_EQ(done.load(), 5);
  runConcurrently({});  // nothing to do
}

// Two tasks that each wait for the other to start: in turn, the first would
// wait its whole time out alone.
TEST(RunConcurrently, TasksRunAtTheSameTime) {
  std::atomic<int> started{0};
  std::atomic<int> metTheOther{0};
  auto meet = [&] {
    ++started;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (started.load() < 2 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (started.load() >= 2) ++metTheOther;
  };
  runConcurrently({meet, meet});
  EXPECT_EQ(metTheOther.load(), 2);
}

TEST(RunConcurrently, TheFirstTasksFailureIsRethrownAfterAllHaveRun) {
  std::atomic<int> ran{0};
  std::vector<std::function<void()>> tasks = {
      [&] { ++ran; },
      [&] {
        ++ran;
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        throw std::runtime_error("second");
      },
      [&] {
        ++ran;
        throw std::runtime_error("third");
      },
  };
  try {
    runConcurrently(tasks);
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()), "second");
  }
  EXPECT_EQ(ran.load(), 3);
}

}  // namespace
}  // namespace spec

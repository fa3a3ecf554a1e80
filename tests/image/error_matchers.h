#pragma once
// Checks for the project's error convention: one line, "<input>: <problem>".
#include <string>

#include <gtest/gtest.h>

#include "engine/base/error.h"

namespace spec::image::test {

// Expects fn to throw a one-line spec::Error that starts with "<input>: " and
// contains `problem`.
template <typename Fn>
void expectErrorNaming(const std::string& input, const std::string& problem, Fn fn) {
  try {
    fn();
    ADD_FAILURE() << "expected spec::Error for " << input;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(input + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace spec::image::test

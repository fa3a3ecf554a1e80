#pragma once
// The check every bad-file test makes, and the small valid file they break.
#include <string>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/gltf_loader.h"
#include "tests/scene/gltf_test_files.h"

namespace spec::scene::checks {

// Loading `path` throws spec::Error: one line of bounded length that starts
// with the path and contains `problem`.
inline void expectLoadError(const std::string& path, const std::string& problem) {
  try {
    loadGltf(path);
    ADD_FAILURE() << path << " loaded without an error; expected: " << problem;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << "message: " << message << "\nexpected: " << problem;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    // Quoted content is cut to 200 characters; a message holds at most a few such quotes.
    EXPECT_LT(message.size(), path.size() + 600) << message.substr(0, 1000);
  }
}

// One triangle with indices; the tests break one part of it.
inline TestGltf triangle() {
  TestGltf file;
  const int position = file.positions(upTriangle());
  const int indices = file.accessor(std::vector<uint16_t>{0, 1, 2}, "SCALAR", kUnsignedShort, 3);
  file.node({{"mesh", file.mesh({{"attributes", {{"POSITION", position}}}, {"indices", indices}})}});
  return file;
}

}  // namespace spec::scene::checks

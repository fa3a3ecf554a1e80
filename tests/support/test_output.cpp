#include "tests/support/test_output.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/image/exr_io.h"

namespace spec::testing {
namespace {

std::string currentTestName() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "no_test";
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)  // parameterized names hold '/'
    if (c == '/') c = '_';
  return name;
}

}  // namespace

std::filesystem::path testOutputDir() {
  // Outside ctest, never the current folder: that is often the source tree.
  const char* dir = std::getenv("SPECULAR_TEST_OUTPUT");
  std::filesystem::path path = dir && *dir ? std::filesystem::path(dir)
                                           : std::filesystem::temp_directory_path() /
                                                 "specular-test-output";
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) fail(path.string(), "cannot create the test output folder: " + error.message());
  return path;
}

std::filesystem::path writeTestImage(const std::string& name, const image::ImageRGBA& image) {
  const std::filesystem::path path = testOutputDir() / (currentTestName() + "." + name + ".exr");
  image::writeExr(path.string(), image);
  return path;
}

std::filesystem::path writeTestImage(const std::string& name, uint32_t width, uint32_t height,
                                     const float* rgba) {
  image::ImageRGBA image(width, height);
  std::memcpy(image.pixels.data(), rgba, image.pixels.size() * sizeof(glm::vec4));
  return writeTestImage(name, image);
}

bool writeTestImageOnFailure(const std::string& name, const image::ImageRGBA& image) {
  if (!::testing::Test::HasFailure()) return false;
  const std::filesystem::path path = writeTestImage(name, image);
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return true;
}

}  // namespace spec::testing

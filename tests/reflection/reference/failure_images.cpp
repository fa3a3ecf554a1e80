#include "failure_images.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/image/exr_io.h"
#include "engine/image/png_io.h"

namespace spec::reference::test {

bool writeImagesOnFailure(const std::string& name, const image::ImageRGBA& actual,
                          const image::ImageRGBA& expected) {
  if (!::testing::Test::HasFailure()) return false;
  const char* folder = std::getenv("SPECULAR_TEST_OUTPUT");
  const std::filesystem::path dir = folder && *folder ? folder : ".";
  std::filesystem::create_directories(dir);
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string file = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
  const std::string stem = (dir / file).string();
  image::writeExr(stem + ".actual.exr", actual);
  image::writeExr(stem + ".expected.exr", expected);
  image::writePng(stem + ".actual.png", actual);
  image::writePng(stem + ".expected.png", expected);
  image::writePng(stem + ".diff.png", image::makeDiffImage(actual, expected));
  std::cerr << "images written to " << stem << ".{actual,expected}.{exr,png} and .diff.png\n";
  return true;
}

}  // namespace spec::reference::test

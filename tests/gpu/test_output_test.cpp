// The support library's image writer: what a failing test leaves behind reads
// back exactly, under the test's own name.
#include <string>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/image/exr_io.h"
#include "tests/support/test_output.h"

namespace spec::testing {
namespace {

TEST(TestOutput, WrittenImageReadsBackExactly) {
  const float rgba[2 * 2 * 4] = {1, 2, 3, 4, 5, 6, 7, 8, -1, 0.5f, 1e6f, 0, 9, 10, 11, 12};
  const std::filesystem::path path = writeTestImage("exact", 2, 2, rgba);
  EXPECT_EQ(path.filename().string(), "TestOutput.WrittenImageReadsBackExactly.exact.exr");
  const image::ImageRGBA back = image::readExr(path.string());
  ASSERT_EQ(back.width, 2u);
  ASSERT_EQ(back.height, 2u);
  EXPECT_EQ(back.at(0, 0), glm::vec4(1, 2, 3, 4));  // row 0 at the top
  EXPECT_EQ(back.at(0, 1), glm::vec4(-1, 0.5f, 1e6f, 0));
  EXPECT_EQ(back.at(1, 1), glm::vec4(9, 10, 11, 12));
  std::filesystem::remove(path);
}

TEST(TestOutput, WritesOnlyAfterAFailureAndRejectsMismatchedImages) {
  EXPECT_FALSE(writeTestImageOnFailure("not_written", image::ImageRGBA(2, 2)));
  image::ImageRGBA broken(2, 2);
  broken.pixels.pop_back();
  EXPECT_THROW(writeTestImage("broken", broken), spec::Error);
}

}  // namespace
}  // namespace spec::testing

#include "engine/image/exr_io.h"

#include <ImfRgbaFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "engine/base/error.h"
#include "tests/image/error_matchers.h"
#include "tests/image/temp_folder.h"

namespace spec::image {
namespace {

using test::expectErrorNaming;
using test::TempFolder;

ImageRGBA randomImage(uint32_t width, uint32_t height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(-4.0f, 100.0f);
  ImageRGBA image(width, height);
  for (glm::vec4& p : image.pixels) p = {value(rng), value(rng), value(rng), value(rng)};
  return image;
}

TEST(Exr, FloatRoundTripIsBitExact) {
  TempFolder folder;
  ImageRGBA image = randomImage(67, 33, 1);  // odd sizes on purpose
  // Values half-float could not hold, and the special ones.
  image.at(0, 0) = {1e-30f, 1e30f, -0.0f, 65520.0f};
  image.at(1, 0) = {std::numeric_limits<float>::infinity(), 1.0f / 3.0f,
                    std::numeric_limits<float>::denorm_min(), 0.1f};
  const std::string path = folder.file("round.exr");
  writeExr(path, image);
  const ImageRGBA read = readExr(path);
  ASSERT_EQ(read.width, image.width);
  ASSERT_EQ(read.height, image.height);
  ASSERT_EQ(read.pixels.size(), image.pixels.size());
  EXPECT_EQ(std::memcmp(read.pixels.data(), image.pixels.data(),
                        image.pixels.size() * sizeof(glm::vec4)),
            0);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"round.exr"});
}

TEST(Exr, ReadsHalfRgbWithOffsetDataWindowAndNoAlpha) {
  TempFolder folder;
  const std::string path = folder.file("half.exr");
  // A 4x3 half-float RGB file whose data window starts at (10, 20).
  const Imath::Box2i window({10, 20}, {13, 22});
  std::vector<Imf::Rgba> pixels(12);
  for (size_t i = 0; i < pixels.size(); ++i)
    pixels[i] = Imf::Rgba(float(i) * 0.5f, 1.0f, -2.0f, 0.25f);
  {
    Imf::RgbaOutputFile file(path.c_str(), Imf::Header(window, window), Imf::WRITE_RGB);
    file.setFrameBuffer(pixels.data() - 10 - 20 * 4, 1, 4);
    file.writePixels(3);
  }
  const ImageRGBA read = readExr(path);
  ASSERT_EQ(read.width, 4u);
  ASSERT_EQ(read.height, 3u);
  for (uint32_t y = 0; y < 3; ++y)
    for (uint32_t x = 0; x < 4; ++x)
      EXPECT_EQ(read.at(x, y), glm::vec4(float(y * 4 + x) * 0.5f, 1.0f, -2.0f, 1.0f))
          << x << "," << y;
}

TEST(Exr, MissingFileNamesTheFile) {
  TempFolder folder;
  const std::string path = folder.file("missing.exr");
  expectErrorNaming(path, "file not found", [&] { readExr(path); });
}

TEST(Exr, NotAnExrNamesTheFile) {
  TempFolder folder;
  const std::string path = folder.file("text.exr");
  std::ofstream(path) << "this is not an image\n";
  expectErrorNaming(path, "not an OpenEXR file", [&] { readExr(path); });
}

TEST(Exr, TruncatedFileNamesTheFile) {
  TempFolder folder;
  const std::string path = folder.file("cut.exr");
  writeExr(path, randomImage(64, 64, 2));
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size / 2);
  expectErrorNaming(path, "cannot read OpenEXR", [&] { readExr(path); });
}

TEST(Exr, FileWithoutColourChannelsNamesTheChannel) {
  TempFolder folder;
  const std::string path = folder.file("luminance.exr");
  std::vector<Imf::Rgba> pixels(4, Imf::Rgba(1, 1, 1, 1));
  {
    Imf::RgbaOutputFile file(path.c_str(), 2, 2, Imf::WRITE_Y);
    file.setFrameBuffer(pixels.data(), 1, 2);
    file.writePixels(2);
  }
  expectErrorNaming(path, "no channel 'R'", [&] { readExr(path); });
}

TEST(Exr, WritingAnEmptyImageOrIntoAMissingFolderFails) {
  TempFolder folder;
  const std::string empty = folder.file("empty.exr");
  expectErrorNaming(empty, "empty image", [&] { writeExr(empty, ImageRGBA()); });
  const std::string nowhere = folder.file("nowhere/out.exr");
  expectErrorNaming(nowhere, "does not exist", [&] { writeExr(nowhere, ImageRGBA(2, 2)); });
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace spec::image

#include "engine/image/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "engine/base/error.h"
#include "engine/image/exr_io.h"
#include "tests/image/error_matchers.h"
#include "tests/image/temp_folder.h"

namespace spec::image {
namespace {

using test::expectErrorNaming;
using test::TempFolder;

constexpr ToneMapSettings kClamp{0.0f, ToneCurve::Clamp};

TEST(Png, RoundTripGivesTheToneMappedValues) {
  TempFolder folder;
  ImageRGBA image(64, 48, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  image.at(1, 0) = {0.5f, 0.0031308f, 1.0f, 0.5f};
  image.at(0, 47) = {4.0f, -1.0f, std::numeric_limits<float>::infinity(), 0.0f};
  image.at(63, 10) = {0.125f, 0.25f, 0.5f, 1.0f};  // at +2 EV: 0.5, 1, 2
  const std::string path = folder.file("round.png");

  writePng(path, image, kClamp);
  ImageRGBA8 read = readPng(path);
  ASSERT_EQ(read.width, 64u);
  ASSERT_EQ(read.height, 48u);
  EXPECT_EQ(read.at(0, 0), glm::u8vec4(0, 0, 0, 255));
  EXPECT_EQ(read.at(1, 0), glm::u8vec4(188, 10, 255, 128));  // sRGB(0.5) = 0.7354
  EXPECT_EQ(read.at(0, 47), glm::u8vec4(255, 0, 255, 0));   // alpha 0 keeps its colour
  EXPECT_EQ(read.pixels, toneMap(image, kClamp).pixels);

  const ToneMapSettings brighter{2.0f, ToneCurve::Clamp};
  writePng(path, image, brighter);
  read = readPng(path);
  EXPECT_EQ(read.at(63, 10), glm::u8vec4(188, 255, 255, 255));
  EXPECT_EQ(read.pixels, toneMap(image, brighter).pixels);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"round.png"});
}

TEST(Png, DisplayPixelsAreWrittenAsTheyAre) {
  TempFolder folder;
  ImageRGBA8 image(5, 3, glm::u8vec4(1, 2, 3, 4));
  image.at(4, 2) = {250, 128, 0, 255};
  const std::string path = folder.file("display.png");
  writePng(path, image);
  EXPECT_EQ(readPng(path).pixels, image.pixels);
}

TEST(Png, MaskRoundTrip) {
  TempFolder folder;
  Mask mask{7, 5, std::vector<uint8_t>(35, 0)};
  mask.at(0, 0) = 1;
  mask.at(6, 4) = 1;
  mask.at(3, 2) = 200;  // any non-zero value is "in"
  const std::string path = folder.file("mask.png");
  writeMaskPng(path, mask);
  const ImageRGBA8 grey = readPng(path);
  EXPECT_EQ(grey.at(3, 2), glm::u8vec4(255, 255, 255, 255));
  EXPECT_EQ(grey.at(1, 0), glm::u8vec4(0, 0, 0, 255));
  const Mask read = readMaskPng(path);
  ASSERT_EQ(read.width, 7u);
  ASSERT_EQ(read.height, 5u);
  for (uint32_t y = 0; y < 5; ++y)
    for (uint32_t x = 0; x < 7; ++x) EXPECT_EQ(read.at(x, y), mask.at(x, y) ? 1 : 0);
}

TEST(Png, MaskFromColourImageCountsAnyNonZeroChannel) {
  TempFolder folder;
  ImageRGBA8 image(3, 1, glm::u8vec4(0, 0, 0, 255));
  image.at(1, 0) = {0, 0, 1, 0};  // dark blue, transparent: still in
  const std::string path = folder.file("colour.png");
  writePng(path, image);
  EXPECT_EQ(readMaskPng(path).values, (std::vector<uint8_t>{0, 1, 0}));
}

TEST(Png, WriteImagePicksTheFormatFromTheExtension) {
  TempFolder folder;
  ImageRGBA image(4, 4, glm::vec4(0.5f, 2.0f, 0.0f, 1.0f));
  writeImage(folder.file("a.EXR"), image);
  writeImage(folder.file("b.png"), image, kClamp);
  EXPECT_EQ(readExr(folder.file("a.EXR")).pixels, image.pixels);
  EXPECT_EQ(readPng(folder.file("b.png")).at(0, 0), glm::u8vec4(188, 255, 0, 255));

  const std::string jpeg = folder.file("c.jpg");
  expectErrorNaming(jpeg, "unsupported image extension '.jpg'",
                    [&] { writeImage(jpeg, image); });
  const std::string bare = folder.file("noextension");
  expectErrorNaming(bare, "no image extension", [&] { writeImage(bare, image); });
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"a.EXR", "b.png"}));
}

TEST(Png, BadFilesNameTheFile) {
  TempFolder folder;
  const std::string missing = folder.file("missing.png");
  expectErrorNaming(missing, "file not found", [&] { readPng(missing); });
  expectErrorNaming(missing, "file not found", [&] { readMaskPng(missing); });

  const std::string text = folder.file("text.png");
  std::ofstream(text) << "not a picture at all";
  expectErrorNaming(text, "not a PNG file", [&] { readPng(text); });

  const std::string exr = folder.file("image.png");
  writeExr(folder.file("image.exr"), ImageRGBA(4, 4));
  std::filesystem::rename(folder.file("image.exr"), exr);
  expectErrorNaming(exr, "not a PNG file", [&] { readPng(exr); });

  const std::string cut = folder.file("cut.png");
  ImageRGBA8 noise(64, 64);
  for (size_t i = 0; i < noise.pixels.size(); ++i)
    noise.pixels[i] = glm::u8vec4(uint8_t(i * 37), uint8_t(i * 11), uint8_t(i >> 3), 255);
  writePng(cut, noise);
  std::filesystem::resize_file(cut, std::filesystem::file_size(cut) / 2);
  expectErrorNaming(cut, "cannot read PNG", [&] { readPng(cut); });
}

TEST(Png, WritingBadImagesFails) {
  TempFolder folder;
  const std::string path = folder.file("bad.png");
  expectErrorNaming(path, "empty image", [&] { writePng(path, ImageRGBA()); });
  ImageRGBA wrongCount(4, 4);
  wrongCount.pixels.pop_back();
  expectErrorNaming(path, "holds 15 pixels", [&] { writePng(path, wrongCount); });
  expectErrorNaming(path, "empty image", [&] { writeMaskPng(path, Mask{}); });
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace spec::image

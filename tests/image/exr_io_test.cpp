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

// Hand-made headers (OpenEXR's layout: magic, version, then attributes of
// name, type, little-endian int32 size and value, ended by an empty name).
std::string littleEndian32(std::initializer_list<int32_t> values) {
  std::string bytes;
  for (int32_t v : values)
    for (int i = 0; i < 4; ++i) bytes += char((uint32_t(v) >> (8 * i)) & 0xFF);
  return bytes;
}
std::string exrAttribute(const std::string& name, const std::string& type, const std::string& value) {
  return name + '\0' + type + '\0' + littleEndian32({int32_t(value.size())}) + value;
}
const std::string kExrStart = std::string("\x76\x2f\x31\x01\x02\x00\x00\x00", 8);  // magic, version 2

// A scan-line header with `channelCount` FLOAT channels and the data window
// (0,0)-(width-1,height-1), then one zero line offset.
std::string exrHeader(int32_t width, int32_t height, int channelCount) {
  std::string channels;
  for (int c = 0; c < channelCount; ++c)
    channels += std::string(1, char('A' + c % 26)) + std::to_string(c) + '\0' + littleEndian32({2, 0, 1, 1});
  channels += '\0';
  const std::string window = littleEndian32({0, 0, width - 1, height - 1});
  return kExrStart + exrAttribute("channels", "chlist", channels) +
         exrAttribute("compression", "compression", std::string(1, '\x03')) +
         exrAttribute("dataWindow", "box2i", window) + exrAttribute("displayWindow", "box2i", window) +
         exrAttribute("lineOrder", "lineOrder", std::string(1, '\0')) + '\0' + std::string(8, '\0');
}

// OpenEXR 3.1 allocates what a header declares before reading it; these are
// refused first, naming the value (each once made OpenEXR ask for 0.5-1.75 GiB).
TEST(Exr, HeadersThatDeclareMoreThanTheFileHoldsAreRefused) {
  TempFolder folder;
  const std::string huge = folder.file("huge_attribute.exr");
  std::ofstream(huge, std::ios::binary)
      << kExrStart + "comment" + '\0' + "opaque" + '\0' + littleEndian32({0x70000000}) + std::string(16, '\0');
  expectErrorNaming(huge, "attribute 'comment' declares 1879048192 bytes", [&] { readExr(huge); });

  const std::string wide = folder.file("wide_line.exr");
  std::ofstream(wide, std::ios::binary) << exrHeader(1 << 24, 1, 1);
  expectErrorNaming(wide, "data window of 16777216x1 pixels is too large", [&] { readExr(wide); });

  const std::string channels = folder.file("many_channels.exr");
  std::ofstream(channels, std::ios::binary) << exrHeader(4, 4, 1000);
  expectErrorNaming(channels, "more than 64 channels", [&] { readExr(channels); });

  // OpenEXR reads a box2i as 16 bytes whatever its declared size: a larger
  // one shifted its reading onto bytes it took for a 1.6 GB attribute.
  const std::string misSized = folder.file("mis_sized_box.exr");
  std::ofstream(misSized, std::ios::binary)
      << kExrStart + exrAttribute("dataWindow", "box2i", littleEndian32({0, 0, 3, 3}) + std::string(117, '\0')) +
             '\0';
  expectErrorNaming(misSized, "attribute 'dataWindow' of type box2i declares 133 bytes, not 16",
                    [&] { readExr(misSized); });

  // OpenEXR reads a channel list, a preview and a string vector by their
  // content under any name: each must fill its declared size. A channel list
  // named "compresls", cut short, once led OpenEXR onto a 1.8 GB allocation.
  const std::string channel = std::string("B") + '\0' + littleEndian32({2, 0, 1, 1});
  const std::string shortList = folder.file("short_channel_list.exr");
  std::ofstream(shortList, std::ios::binary)
      << kExrStart + exrAttribute("compresls", "chlist", channel + '\0' + std::string(8, '\0')) + '\0';
  expectErrorNaming(shortList, "channel list ends before its declared size", [&] { readExr(shortList); });
  const std::string preview = folder.file("preview.exr");
  std::ofstream(preview, std::ios::binary)
      << kExrStart + exrAttribute("preview", "preview", littleEndian32({30000, 30000})) + '\0';
  expectErrorNaming(preview, "preview 'preview' of 30000x30000 pixels does not fill its declared size",
                    [&] { readExr(preview); });
  // 2^31 x 2^31 pixels of 4 bytes is 2^64 bytes: a product that wraps to 0
  // must not pass for an empty preview.
  const std::string wrapping = folder.file("wrapping_preview.exr");
  std::ofstream(wrapping, std::ios::binary)
      << kExrStart + exrAttribute("preview", "preview", littleEndian32({int32_t(0x80000000u), int32_t(0x80000000u)})) +
             '\0';
  expectErrorNaming(wrapping, "preview 'preview' of 2147483648x2147483648 pixels does not fill its declared size",
                    [&] { readExr(wrapping); });
  const std::string strings = folder.file("strings.exr");
  std::ofstream(strings, std::ios::binary)
      << kExrStart + exrAttribute("multiView", "stringvector", littleEndian32({1 << 30}) + "left") + '\0';
  expectErrorNaming(strings, "string vector 'multiView' holds a string of 1073741824 bytes",
                    [&] { readExr(strings); });
  const std::string floats = folder.file("floats.exr");
  std::ofstream(floats, std::ios::binary) << kExrStart + exrAttribute("weights", "floatvector", "abcdef") + '\0';
  expectErrorNaming(floats, "float vector 'weights' declares 6 bytes", [&] { readExr(floats); });

  const std::string headerOnly = folder.file("magic_and_version_only.exr");
  std::ofstream(headerOnly, std::ios::binary) << kExrStart;
  expectErrorNaming(headerOnly, "header truncated", [&] { readExr(headerOnly); });

  const std::string multiPart = folder.file("multi_part.exr");
  std::string bytes = exrHeader(4, 4, 3);
  bytes[5] = 0x10;  // version flags: multi-part
  std::ofstream(multiPart, std::ios::binary) << bytes;
  expectErrorNaming(multiPart, "multi-part", [&] { readExr(multiPart); });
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

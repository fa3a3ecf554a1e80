#include "engine/image/png_io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "engine/image/exr_io.h"

namespace spec::image {
namespace {

static_assert(sizeof(glm::u8vec4) == 4, "pixels must be tightly packed RGBA8");

void checkSize(const std::string& path, uint32_t width, uint32_t height, size_t count) {
  if (width == 0 || height == 0) fail(path, "cannot write an empty image");
  if (count != size_t(width) * height)
    fail(path, "image of " + std::to_string(width) + "x" + std::to_string(height) + " holds " +
                   std::to_string(count) + " pixels");
  // stb_image_write takes int sizes and strides.
  if (width > (1u << 24) || height > (1u << 24)) fail(path, "image is too large for PNG");
}

void writePngBytes(const std::string& path, uint32_t width, uint32_t height, int components,
                   const void* data) {
  writeFileAtomically(path, [&](const std::string& temporaryPath) {
    if (!stbi_write_png(temporaryPath.c_str(), int(width), int(height), components, data,
                        int(width) * components))
      fail(path, std::string("cannot write PNG: ") + std::strerror(errno));
  });
}

// Checks existence and the PNG signature, so a wrong file gets a clear error
// rather than stb's terse reason (stb would also decode JPEG, BMP, ...).
void checkPngFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
  static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                              '\r', '\n', 0x1a, '\n'};
  std::array<unsigned char, 8> head{};
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  if (!in || head != kSignature) fail(path, "not a PNG file");
}

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

ImageRGBA8 loadRgba8(const std::string& path) {
  checkPngFile(path);
  int width = 0, height = 0, components = 0;
  std::unique_ptr<unsigned char, StbFree> data(
      stbi_load(path.c_str(), &width, &height, &components, 4));
  if (!data)
    fail(path, std::string("cannot read PNG (truncated or corrupt): ") + stbi_failure_reason());
  ImageRGBA8 image{uint32_t(width), uint32_t(height)};
  std::memcpy(image.pixels.data(), data.get(), image.pixels.size() * 4);
  return image;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

void writePng(const std::string& path, const ImageRGBA& image, const ToneMapSettings& settings) {
  checkSize(path, image.width, image.height, image.pixels.size());
  writePng(path, toneMap(image, settings));
}

void writePng(const std::string& path, const ImageRGBA8& image) {
  checkSize(path, image.width, image.height, image.pixels.size());
  writePngBytes(path, image.width, image.height, 4, image.pixels.data());
}

void writeMaskPng(const std::string& path, const Mask& mask) {
  checkSize(path, mask.width, mask.height, mask.values.size());
  std::vector<uint8_t> grey(mask.values.size());
  std::transform(mask.values.begin(), mask.values.end(), grey.begin(),
                 [](uint8_t v) { return uint8_t(v ? 255 : 0); });
  writePngBytes(path, mask.width, mask.height, 1, grey.data());
}

ImageRGBA8 readPng(const std::string& path) { return loadRgba8(path); }

Mask readMaskPng(const std::string& path) {
  const ImageRGBA8 image = loadRgba8(path);
  Mask mask{image.width, image.height, std::vector<uint8_t>(image.pixels.size())};
  std::transform(image.pixels.begin(), image.pixels.end(), mask.values.begin(),
                 [](glm::u8vec4 p) { return uint8_t(p.r || p.g || p.b ? 1 : 0); });
  return mask;
}

void writeImage(const std::string& path, const ImageRGBA& image,
                const ToneMapSettings& settings) {
  const std::string ext = lowerExtension(path);
  if (ext == ".exr") return writeExr(path, image);
  if (ext == ".png") return writePng(path, image, settings);
  if (ext.empty()) fail(path, "no image extension (use .exr or .png)");
  fail(path, "unsupported image extension '" + ext + "' (use .exr or .png)");
}

}  // namespace spec::image

#include "engine/image/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfTestFile.h>

#include <algorithm>
#include <exception>
#include <filesystem>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "engine/image/exr_header_check.h"

namespace spec::image {
namespace {

static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "pixels must be tightly packed RGBA floats");

constexpr size_t kPixelStride = sizeof(glm::vec4);

// OpenEXR messages may span lines; spec::Error messages are one line.
std::string oneLine(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

}  // namespace

void writeExr(const std::string& path, const ImageRGBA& image) {
  if (image.width == 0 || image.height == 0) fail(path, "cannot write an empty image");
  if (image.pixels.size() != size_t(image.width) * image.height)
    fail(path, "image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   " holds " + std::to_string(image.pixels.size()) + " pixels");

  writeFileAtomically(path, [&](const std::string& temporaryPath) {
    try {
      Imf::Header header(int(image.width), int(image.height));
      header.compression() = Imf::ZIP_COMPRESSION;
      const char* names[4] = {"R", "G", "B", "A"};
      for (const char* name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));

      // OpenEXR's Slice takes a non-const pointer even for writing.
      char* base = reinterpret_cast<char*>(const_cast<glm::vec4*>(image.pixels.data()));
      Imf::FrameBuffer frameBuffer;
      for (size_t c = 0; c < 4; ++c)
        frameBuffer.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), kPixelStride,
                                                kPixelStride * image.width));
      Imf::OutputFile file(temporaryPath.c_str(), header);
      file.setFrameBuffer(frameBuffer);
      file.writePixels(int(image.height));
    } catch (const std::exception& e) {
      fail(path, "cannot write OpenEXR: " + oneLine(e.what()));
    }
  });
}

ImageRGBA readExr(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
  if (!Imf::isOpenExrFile(path.c_str())) fail(path, "not an OpenEXR file");
  checkExrHeader(path);  // before OpenEXR allocates what the header declares

  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int64_t width = int64_t(window.max.x) - window.min.x + 1;
    const int64_t height = int64_t(window.max.y) - window.min.y + 1;
    if (width <= 0 || height <= 0) fail(path, "empty data window");

    const Imf::ChannelList& channels = file.header().channels();
    for (const char* name : {"R", "G", "B"})
      if (!channels.findChannel(name))
        fail(path, std::string("no channel '") + name + "' (R, G and B are required)");
    for (auto it = channels.begin(); it != channels.end(); ++it)
      if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
        fail(path, std::string("channel '") + it.name() + "' is subsampled (not supported)");

    ImageRGBA image(uint32_t(width), uint32_t(height), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    Imf::FrameBuffer frameBuffer;
    const char* names[4] = {"R", "G", "B", "A"};
    for (size_t c = 0; c < 4; ++c) {
      if (!channels.findChannel(names[c])) continue;  // alpha stays 1
      // Make() offsets the pointer by the data window origin; OpenEXR converts
      // HALF and UINT channels to FLOAT.
      frameBuffer.insert(names[c],
                         Imf::Slice::Make(Imf::FLOAT, &image.pixels[0][int(c)], window,
                                          kPixelStride, kPixelStride * image.width));
    }
    file.setFrameBuffer(frameBuffer);
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, "cannot read OpenEXR: " + oneLine(e.what()));
  }
}

}  // namespace spec::image

#include "engine/image/exr_header_check.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

#include "engine/base/error.h"

namespace spec::image {
namespace {

// The version field's flags (OpenEXR file layout, "version field").
constexpr uint32_t kSingleTileFlag = 0x200;
constexpr uint32_t kNonImageFlag = 0x800;  // deep data
constexpr uint32_t kMultiPartFlag = 0x1000;

// Little-endian reads over the header bytes; OpenEXR stores every number so.
class HeaderReader {
 public:
  HeaderReader(const std::string& path, std::vector<char> bytes) : path_(path), bytes_(std::move(bytes)) {}

  size_t left() const { return bytes_.size() - at_; }

  std::string name(const char* what) {
    if (left() == 0) fail(path_, "header truncated");
    const char* start = bytes_.data() + at_;
    const void* end = std::memchr(start, '\0', std::min<size_t>(left(), 256));
    if (!end) fail(path_, std::string("header truncated or ") + what + " longer than 255 characters");
    std::string text(start, static_cast<const char*>(end));
    at_ += text.size() + 1;
    return text;
  }

  int32_t int32() {
    if (left() < 4) fail(path_, "header truncated");
    uint32_t value = 0;
    for (int i = 3; i >= 0; --i) value = (value << 8) | uint8_t(bytes_[at_ + size_t(i)]);
    at_ += 4;
    return int32_t(value);
  }

  HeaderReader value(size_t size) {
    HeaderReader part(path_, std::vector<char>(bytes_.begin() + long(at_), bytes_.begin() + long(at_ + size)));
    at_ += size;
    return part;
  }

 private:
  const std::string& path_;
  std::vector<char> bytes_;
  size_t at_ = 0;
};

std::vector<char> headerBytes(const std::string& path, uint64_t maxBytes) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) fail(path, "cannot open");
  const std::streamoff fileSize = file.tellg();
  file.seekg(0);
  // The header is never longer than the file: a small image needs no 16 MiB buffer.
  std::vector<char> bytes(size_t(std::min<uint64_t>(maxBytes, uint64_t(std::max<std::streamoff>(fileSize, 0)))));
  file.read(bytes.data(), std::streamsize(bytes.size()));
  bytes.resize(size_t(file.gcount()));
  return bytes;
}

// The value sizes of OpenEXR's fixed-size attribute types. OpenEXR reads such
// a value by its type, not by the declared size, so a size that disagrees
// would put its reading elsewhere than this walk (a 133-byte box2i once made
// it read an opaque attribute of 1.6 GB further on).
int32_t fixedValueSize(const std::string& type) {
  static const std::pair<const char*, int32_t> sizes[] = {
      {"box2i", 16}, {"box2f", 16}, {"compression", 1}, {"lineOrder", 1}, {"envmap", 1},
      {"deepImageState", 1}, {"float", 4}, {"int", 4}, {"double", 8}, {"v2i", 8}, {"v2f", 8},
      {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}, {"m33f", 36}, {"m33d", 72}, {"m44f", 64},
      {"m44d", 128}, {"tiledesc", 9}, {"chromaticities", 32}, {"keycode", 28}, {"timecode", 8},
      {"rational", 8}};
  for (const auto& [name, size] : sizes)
    if (type == name) return size;
  return -1;  // sized by the declaration (string, chlist, preview, opaque types)
}

void checkDataWindow(const std::string& path, HeaderReader value, const ExrHeaderLimits& limits) {
  const int64_t minX = value.int32(), minY = value.int32(), maxX = value.int32(), maxY = value.int32();
  const int64_t width = maxX - minX + 1, height = maxY - minY + 1;
  if (width <= 0 || height <= 0) fail(path, "empty data window");
  if (width > limits.maxSide || height > limits.maxSide ||
      uint64_t(width) * uint64_t(height) > limits.maxPixels)
    fail(path, "data window of " + std::to_string(width) + "x" + std::to_string(height) +
                   " pixels is too large (at most " + std::to_string(limits.maxSide) + " a side and " +
                   std::to_string(limits.maxPixels) + " pixels)");
}

void checkChannels(const std::string& path, HeaderReader value, const ExrHeaderLimits& limits) {
  uint32_t count = 0;
  while (!value.name("a channel name").empty()) {
    value.int32();  // pixel type
    value.int32();  // pLinear and reserved bytes
    value.int32();  // x sampling
    value.int32();  // y sampling
    if (++count > limits.maxChannels)
      fail(path, "more than " + std::to_string(limits.maxChannels) + " channels");
  }
  // OpenEXR reads the list up to its terminator, whatever the declared size.
  if (value.left() != 0) fail(path, "channel list ends before its declared size");
}

// A preview image: width and height, then 4 bytes a pixel. OpenEXR allocates
// and reads width x height pixels whatever the declared size.
void checkPreview(const std::string& path, const std::string& name, HeaderReader value) {
  const uint64_t width = uint32_t(value.int32()), height = uint32_t(value.int32());
  // width * height fits 64 bits; times 4 it could wrap (2^31 x 2^31 to 0).
  if (value.left() % 4 != 0 || width * height != value.left() / 4)
    fail(path, "preview '" + name + "' of " + std::to_string(width) + "x" + std::to_string(height) +
                   " pixels does not fill its declared size");
}

// Strings, each after its int32 length: OpenEXR reads them while it has read
// less than the declared size, so a length must not run past it.
void checkStringVector(const std::string& path, const std::string& name, HeaderReader value) {
  while (value.left() > 0) {
    const int32_t length = value.int32();
    if (length < 0 || size_t(length) > value.left())
      fail(path, "string vector '" + name + "' holds a string of " + std::to_string(length) +
                     " bytes past its declared size");
    value.value(size_t(length));
  }
}

void checkTiles(const std::string& path, HeaderReader value, const ExrHeaderLimits& limits) {
  const uint32_t xSize = uint32_t(value.int32()), ySize = uint32_t(value.int32());
  if (xSize == 0 || ySize == 0 || xSize > limits.maxSide || ySize > limits.maxSide)
    fail(path, "tiles of " + std::to_string(xSize) + "x" + std::to_string(ySize) +
                   " pixels (at most " + std::to_string(limits.maxSide) + " a side)");
}

}  // namespace

void checkExrHeader(const std::string& path, const ExrHeaderLimits& limits) {
  HeaderReader header(path, headerBytes(path, limits.maxHeaderBytes));
  header.int32();  // magic, checked by the caller
  const uint32_t version = uint32_t(header.int32());
  if (version & kMultiPartFlag) fail(path, "multi-part OpenEXR files are not supported");
  if (version & kNonImageFlag) fail(path, "deep OpenEXR files are not supported");
  bool hasDataWindow = false;
  for (;;) {
    const std::string name = header.name("an attribute name");
    if (name.empty()) break;
    const std::string type = header.name("an attribute type");
    const int32_t size = header.int32();
    if (size < 0 || size_t(size) > header.left())
      fail(path, "attribute '" + name + "' declares " + std::to_string(size) + " bytes, " +
                     std::to_string(header.left()) + " are left in the header");
    const int32_t expected = fixedValueSize(type);
    if (expected >= 0 && size != expected)
      fail(path, "attribute '" + name + "' of type " + type + " declares " + std::to_string(size) +
                     " bytes, not " + std::to_string(expected));
    HeaderReader value = header.value(size_t(size));
    // OpenEXR reads the self-delimiting types by their content under any
    // name, so each must fill its declared size exactly or the walk would
    // part from OpenEXR's reading (a channel list named other than
    // "channels" once led it onto a 1.8 GB opaque attribute).
    if (name == "dataWindow" && type == "box2i") {
      checkDataWindow(path, value, limits);
      hasDataWindow = true;
    } else if (type == "chlist") {
      checkChannels(path, value, limits);
    } else if (type == "preview") {
      checkPreview(path, name, value);
    } else if (type == "stringvector") {
      checkStringVector(path, name, value);
    } else if (type == "floatvector" && size % 4 != 0) {
      fail(path, "float vector '" + name + "' declares " + std::to_string(size) + " bytes, not a multiple of 4");
    } else if (name == "tiles" && type == "tiledesc" && (version & kSingleTileFlag)) {
      checkTiles(path, value, limits);
    }
  }
  if (!hasDataWindow) fail(path, "no dataWindow attribute");
}

}  // namespace spec::image

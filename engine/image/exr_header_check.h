#pragma once
// A walk over an OpenEXR file's header before OpenEXR itself opens it.
// OpenEXR 3.1 trusts the header: InputFile allocates an attribute's declared
// size before reading it (a 43-byte file can ask for 1.75 GiB) and sizes its
// line buffers from the data window and channel list before the caller can
// look at them (one ZIP row 2^24 pixels wide is 512 MiB). This check reads
// the header bytes itself and refuses, naming the value, what would make
// OpenEXR allocate more than the file could ever fill.
#include <cstdint>
#include <string>

namespace spec::image {

struct ExrHeaderLimits {
  uint32_t maxSide = 16384;               // pixels across or down the data window (and a tile)
  uint64_t maxPixels = uint64_t(1) << 26;  // in the data window: 1 GiB as RGBA32F
  uint32_t maxChannels = 64;
  uint64_t maxHeaderBytes = uint64_t(1) << 24;
};

// Throws spec::Error("<path>: <problem>") for a header that is truncated,
// declares an attribute larger than the bytes left in the file, is multi-part
// or deep (not supported), or whose data window, tile size or channel count
// exceeds `limits`.
void checkExrHeader(const std::string& path, const ExrHeaderLimits& limits = {});

}  // namespace spec::image

#pragma once
// OpenEXR files of linear radiance, through OpenEXR 3.1.
#include <string>

#include "engine/image/image.h"

namespace spec::image {

// Writes channels R, G, B, A as 32-bit FLOAT (so a round trip is exact), ZIP
// compressed (lossless), scan-line, data window (0,0)-(width-1,height-1), row 0
// at the top. Written through writeFileAtomically. Throws spec::Error naming
// `path` for an empty image, a pixel count that does not match the size, or a
// failed write.
void writeExr(const std::string& path, const ImageRGBA& image);

// Reads a scan-line or tiled EXR with channels R, G, B (A optional, 1 when
// absent) of any pixel type (HALF, FLOAT, UINT are converted to float). A data
// window that does not start at (0,0) is read as if it did. Throws
// spec::Error("<path>: <problem>") for a missing file, a file that is not
// OpenEXR, missing R/G/B channels, or a truncated or corrupt file.
ImageRGBA readExr(const std::string& path);

}  // namespace spec::image

#pragma once
// The outputs of `specular demo` besides its PNGs: the output folder (made
// before any work), the MP4 (through ffmpeg, only where it is installed) and
// the text of a frame time.
#include <cstdint>
#include <string>

namespace spec::cli {

// `folder` exists as a folder, or is created when its parent is one. Throws
// UsageError("<option> <folder>: ...") otherwise; writes nothing else.
void prepareOutputFolder(const std::string& option, const std::string& folder);

// Whether an executable `ffmpeg` is on PATH.
bool ffmpegOnPath();

// Encodes folder/frame_%05d.png from frame `first` at 30 frames a second into
// `video` (H.264, yuv420p), written atomically. Throws spec::Error naming
// ffmpeg when it fails.
void encodeVideo(const std::string& folder, uint32_t first, const std::string& video);

std::string formatMilliseconds(double milliseconds);

}  // namespace spec::cli

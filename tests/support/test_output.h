#pragma once
// Images that a failing test leaves behind for a person to look at, in
// $SPECULAR_TEST_OUTPUT (set by ctest; $TMPDIR/specular-test-output when unset), named
// "<suite>.<test>.<name>.exr": linear 32-bit float RGBA through the image
// layer's writeExr, so nothing is lost to tone mapping or quantization.
#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/image/image.h"

namespace spec::testing {

// The folder, created if missing.
std::filesystem::path testOutputDir();

// Writes `image` and returns the path; throws spec::Error when it cannot.
std::filesystem::path writeTestImage(const std::string& name, const image::ImageRGBA& image);
// Writes RGBA floats, width * height * 4, row 0 at the top.
std::filesystem::path writeTestImage(const std::string& name, uint32_t width, uint32_t height,
                                     const float* rgba);

// writeTestImage only when the current test has already failed; returns
// whether it wrote. Call it after the image's EXPECTs.
bool writeTestImageOnFailure(const std::string& name, const image::ImageRGBA& image);

}  // namespace spec::testing

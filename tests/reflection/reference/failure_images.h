#pragma once
// Leaves the actual, expected and difference images of a failed image check in
// $SPECULAR_TEST_OUTPUT (the current folder when unset) for a person to see:
// <test>.<name>.actual.exr, .expected.exr (linear float), the same tone
// mapped as .png, and the false-colour .diff.png.
#include <string>

#include "engine/image/image.h"

namespace spec::reference::test {

// Writes the three images only if the current test has failed; call it after
// the image's EXPECTs. Returns whether it wrote.
bool writeImagesOnFailure(const std::string& name, const image::ImageRGBA& actual,
                          const image::ImageRGBA& expected);

}  // namespace spec::reference::test

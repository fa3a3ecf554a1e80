// libFuzzer target: spec::image::readExr (what `specular compare` reads) on
// arbitrary bytes. A bad file must end in a spec::Error naming it; a file that
// reads must give width * height pixels. OpenEXR's own exceptions escaping the
// reader, a crash, a leak or an oversized allocation are findings.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/base/error.h"
#include "engine/image/exr_io.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = spec::fuzz::writeInputFile(data, size, ".exr");
  try {
    const spec::image::ImageRGBA image = spec::image::readExr(path);
    if (image.width == 0 || image.height == 0 || image.pixels.size() != size_t(image.width) * image.height) {
      std::fprintf(stderr, "readExr returned %ux%u with %zu pixels\n", image.width, image.height,
                   image.pixels.size());
      std::abort();
    }
  } catch (const spec::Error&) {
    // The promised outcome for a bad file.
  }
  return 0;
}

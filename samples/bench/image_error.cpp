#include "samples/bench/image_error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/image/tonemap.h"
#include "samples/bench/bench_stats.h"

namespace spec::bench {

ImageError reflectorImageError(const image::ImageRGBA& image, const image::Mask& mask,
                               const image::ImageRGBA& reference, const image::Mask& referenceMask) {
  const size_t count = size_t(image.width) * image.height;
  if (reference.width != image.width || reference.height != image.height || mask.values.size() != count ||
      referenceMask.values.size() != count || image.pixels.size() != count || reference.pixels.size() != count)
    fail("image error", "the image, the reference and their masks differ in size");
  const image::ToneMapSettings settings;
  std::vector<double> errors;
  for (size_t i = 0; i < count; ++i) {
    if (!mask.values[i] || !referenceMask.values[i]) continue;
    const glm::u8vec4 a = image::toneMapPixel(image.pixels[i], settings);
    const glm::u8vec4 b = image::toneMapPixel(reference.pixels[i], settings);
    int largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(a[c]) - int(b[c])));
    errors.push_back(double(largest) / 255.0);
  }
  ImageError e;
  e.pixels = errors.size();
  if (errors.empty()) return e;
  e.mean = mean(errors);
  e.shareOver2of255 =
      double(std::count_if(errors.begin(), errors.end(), [](double x) { return x > 2.0 / 255.0 + 1e-9; })) /
      double(errors.size());
  e.p99 = percentile(std::move(errors), 0.99);
  return e;
}

}  // namespace spec::bench

#pragma once
// The image error of a rendering against the reference over the reflector's
// pixels, as compare.h measures a pixel (both tone mapped to 8 bits, a
// pixel's error the largest of its R, G, B differences, in [0,1]), summarised
// as the mean, the 99th percentile and the share of pixels over 2/255.
#include <cstdint>

#include "engine/image/image.h"

namespace spec::bench {

struct ImageError {
  double mean = 0.0;
  double p99 = 0.0;
  double shareOver2of255 = 0.0;
  uint64_t pixels = 0;  // compared (reflector pixels in both images)
};

// Pixels where both masks are set. Throws spec::Error when the sizes differ.
ImageError reflectorImageError(const image::ImageRGBA& image, const image::Mask& mask,
                               const image::ImageRGBA& reference, const image::Mask& referenceMask);

}  // namespace spec::bench

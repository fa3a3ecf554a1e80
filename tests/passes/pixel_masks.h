#pragma once
// Pixel masks for the reflection image tests: which pixels to compare or count.
#include <cstdint>
#include <vector>

#include "engine/image/image.h"

namespace spec::passes_test {

// The pixels where both masks are set (same size).
image::Mask both(const image::Mask& a, const image::Mask& b);
// The set pixels.
uint64_t count(const image::Mask& m);
// The pixels of an instance-id image (instance index + 1, 0: background) that
// show `instance`.
image::Mask instancePixels(const std::vector<uint32_t>& instanceIds, uint32_t width,
                           uint32_t height, uint32_t instance);
// The pixels of `where` whose tone-mapped 8-bit colours (compare.h's default
// settings) differ by more than threshold * 255 in some channel.
image::Mask differing(const image::ImageRGBA& a, const image::ImageRGBA& b,
                      const image::Mask& where, float threshold);

}  // namespace spec::passes_test

#include "tests/passes/pixel_masks.h"

#include <algorithm>

#include "engine/image/tonemap.h"

namespace spec::passes_test {

image::Mask both(const image::Mask& a, const image::Mask& b) {
  image::Mask m = a;
  for (size_t i = 0; i < m.values.size(); ++i) m.values[i] = a.values[i] && b.values[i];
  return m;
}

uint64_t count(const image::Mask& m) {
  uint64_t n = 0;
  for (uint8_t v : m.values) n += v != 0;
  return n;
}

image::Mask instancePixels(const std::vector<uint32_t>& instanceIds, uint32_t width,
                           uint32_t height, uint32_t instance) {
  image::Mask m;
  m.width = width;
  m.height = height;
  m.values.resize(instanceIds.size());
  for (size_t i = 0; i < instanceIds.size(); ++i) m.values[i] = instanceIds[i] == instance + 1;
  return m;
}

image::Mask differing(const image::ImageRGBA& a, const image::ImageRGBA& b,
                      const image::Mask& where, float threshold) {
  const image::ToneMapSettings toneMap;
  image::Mask m = where;
  for (size_t i = 0; i < m.values.size(); ++i) {
    if (!m.values[i]) continue;
    const glm::ivec4 difference = glm::abs(glm::ivec4(image::toneMapPixel(a.pixels[i], toneMap)) -
                                           glm::ivec4(image::toneMapPixel(b.pixels[i], toneMap)));
    m.values[i] = float(std::max({difference.r, difference.g, difference.b})) > threshold * 255.0f;
  }
  return m;
}

}  // namespace spec::passes_test

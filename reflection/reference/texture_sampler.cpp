#include "reflection/reference/texture_sampler.h"

#include <array>
#include <cmath>

namespace spec::reference {
namespace {

// The exact sRGB transfer function, as VK_FORMAT_R8G8B8A8_SRGB decodes it.
float srgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

const std::array<float, 256>& srgbTable() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> values{};
    for (int i = 0; i < 256; ++i) values[i] = srgbToLinear(float(i) / 255.0f);
    return values;
  }();
  return table;
}

uint32_t wrap(int64_t i, uint32_t size) {
  const int64_t n = int64_t(size);
  return uint32_t(((i % n) + n) % n);
}

glm::vec4 texel(const scene::Texture& texture, uint32_t x, uint32_t y) {
  const std::array<float, 256>& decode = srgbTable();
  const uint8_t* p = &texture.rgba8[(size_t(y) * texture.width + x) * 4];
  return {decode[p[0]], decode[p[1]], decode[p[2]], float(p[3]) / 255.0f};
}

}  // namespace

glm::vec4 sampleBaseColor(const scene::Texture& texture, glm::vec2 uv) {
  // Repeat first (keeps the integer parts small), then continuous texel
  // coordinates with texel centres at integers.
  const double u = double(uv.x) - std::floor(double(uv.x));
  const double v = double(uv.y) - std::floor(double(uv.y));
  const double sx = u * texture.width - 0.5;
  const double sy = v * texture.height - 0.5;
  const double fx = std::floor(sx);
  const double fy = std::floor(sy);
  const float wx = float(sx - fx);
  const float wy = float(sy - fy);
  const uint32_t x0 = wrap(int64_t(fx), texture.width), x1 = wrap(int64_t(fx) + 1, texture.width);
  const uint32_t y0 = wrap(int64_t(fy), texture.height), y1 = wrap(int64_t(fy) + 1, texture.height);
  const glm::vec4 top = glm::mix(texel(texture, x0, y0), texel(texture, x1, y0), wx);
  const glm::vec4 bottom = glm::mix(texel(texture, x0, y1), texel(texture, x1, y1), wx);
  return glm::mix(top, bottom, wy);
}

}  // namespace spec::reference

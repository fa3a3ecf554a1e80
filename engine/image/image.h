#pragma once
// A linear HDR image on the CPU: what the renderers produce and the writers,
// readers and comparison tools consume. Row 0 is the top of the picture.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace spec::image {

struct ImageRGBA {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> pixels;  // linear radiance, row-major, width * height

  ImageRGBA() = default;
  ImageRGBA(uint32_t w, uint32_t h, glm::vec4 fill = glm::vec4(0.0f))
      : width(w), height(h), pixels(size_t(w) * h, fill) {}

  glm::vec4& at(uint32_t x, uint32_t y) { return pixels[size_t(y) * width + x]; }
  const glm::vec4& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// A display-ready 8-bit image (sRGB-encoded colour, linear alpha), as stored in
// a PNG: what the tone mapper produces and readPng returns. Row 0 is the top.
struct ImageRGBA8 {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::u8vec4> pixels;  // row-major, width * height

  ImageRGBA8() = default;
  ImageRGBA8(uint32_t w, uint32_t h, glm::u8vec4 fill = glm::u8vec4(0))
      : width(w), height(h), pixels(size_t(w) * h, fill) {}

  glm::u8vec4& at(uint32_t x, uint32_t y) { return pixels[size_t(y) * width + x]; }
  const glm::u8vec4& at(uint32_t x, uint32_t y) const { return pixels[size_t(y) * width + x]; }
};

// A per-pixel mask (0 or 1), for example where a reflector is visible.
// Readers and comparisons treat any non-zero value as 1.
struct Mask {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> values;  // row-major, width * height

  uint8_t& at(uint32_t x, uint32_t y) { return values[size_t(y) * width + x]; }
  uint8_t at(uint32_t x, uint32_t y) const { return values[size_t(y) * width + x]; }
};

}  // namespace spec::image

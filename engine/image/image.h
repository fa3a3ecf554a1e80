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

// A per-pixel mask (0 or 1), for example where a reflector is visible.
struct Mask {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> values;
};

}  // namespace spec::image

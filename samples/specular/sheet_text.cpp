#include "samples/specular/sheet_text.h"

#include <algorithm>
#include <vector>

#include <stb/stb_easy_font.h>

namespace spec::cli {

int textLineHeight(int scale) { return 12 * scale; }

void drawText(image::ImageRGBA8& target, int x, int y, const std::string& text, glm::u8vec4 color, int scale) {
  // stb_easy_font emits 4 vertices of 16 bytes (x, y, z, rgba) per quad; about
  // 270 bytes a character is its documented worst case.
  std::vector<char> vertices(text.size() * 300 + 64);
  std::string copy = text;
  const int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), nullptr, vertices.data(), int(vertices.size()));
  for (int q = 0; q < quads; ++q) {
    const float* corner0 = reinterpret_cast<const float*>(vertices.data() + q * 64);
    const float* corner2 = reinterpret_cast<const float*>(vertices.data() + q * 64 + 32);
    const int x0 = x + int(corner0[0]) * scale, y0 = y + int(corner0[1]) * scale;
    const int x1 = x + int(corner2[0]) * scale, y1 = y + int(corner2[1]) * scale;
    for (int py = std::max(y0, 0); py < std::min(y1, int(target.height)); ++py)
      for (int px = std::max(x0, 0); px < std::min(x1, int(target.width)); ++px) target.at(px, py) = color;
  }
}

}  // namespace spec::cli

#pragma once
// Captions on the comparison sheet: stb_easy_font's bitmap glyphs drawn into an
// 8-bit image (each glyph is a handful of axis-aligned quads).
#include <string>

#include <glm/glm.hpp>

#include "engine/image/image.h"

namespace spec::cli {

// Draws `text` with its top-left corner at (x, y), glyphs magnified `scale`
// times; '\n' starts a new line. Pixels outside the image are skipped.
void drawText(image::ImageRGBA8& target, int x, int y, const std::string& text, glm::u8vec4 color, int scale = 1);

// The height in pixels of one line of text at `scale`.
int textLineHeight(int scale = 1);

}  // namespace spec::cli

#include "samples/specular/compare_sheet.h"

#include <algorithm>

#include "engine/base/error.h"
#include "samples/specular/sheet_text.h"

namespace spec::cli {
namespace {

constexpr int kMargin = 12;
constexpr int kTextScale = 2;
constexpr glm::u8vec4 kBackground(24, 24, 28, 255);
constexpr glm::u8vec4 kTitleColor(240, 240, 240, 255);
constexpr glm::u8vec4 kCaptionColor(200, 210, 120, 255);

int lineCount(const std::string& text) {
  return text.empty() ? 0 : 1 + int(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

image::ImageRGBA8 composeSheet(const std::vector<SheetPanel>& panels, uint32_t columns) {
  if (panels.empty() || columns == 0) fail("compare sheet", "no panels");
  const uint32_t w = panels[0].picture.width, h = panels[0].picture.height;
  int captionLines = 0;
  for (const SheetPanel& panel : panels) {
    if (panel.picture.width != w || panel.picture.height != h)
      fail("compare sheet", "panel '" + panel.title + "' differs in size from the first");
    captionLines = std::max(captionLines, lineCount(panel.caption));
  }
  const int line = textLineHeight(kTextScale);
  const int cellWidth = int(w) + kMargin;
  const int cellHeight = line + int(h) + captionLines * line + kMargin * 2;
  const uint32_t rows = uint32_t((panels.size() + columns - 1) / columns);
  image::ImageRGBA8 sheet(uint32_t(kMargin + cellWidth * int(columns)), uint32_t(kMargin + cellHeight * int(rows)),
                          kBackground);
  for (size_t i = 0; i < panels.size(); ++i) {
    const int left = kMargin + cellWidth * int(i % columns);
    const int top = kMargin + cellHeight * int(i / columns);
    drawText(sheet, left, top, panels[i].title, kTitleColor, kTextScale);
    const int pictureTop = top + line + kMargin / 2;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) sheet.at(uint32_t(left) + x, uint32_t(pictureTop) + y) = panels[i].picture.at(x, y);
    drawText(sheet, left, pictureTop + int(h) + kMargin / 2, panels[i].caption, kCaptionColor, kTextScale);
  }
  return sheet;
}

}  // namespace spec::cli

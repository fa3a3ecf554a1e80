#pragma once
// The comparison sheet of `specular render --compare`: equally sized panels in
// a grid, each with a title above and caption lines (metrics) below.
#include <string>
#include <vector>

#include "engine/image/image.h"

namespace spec::cli {

struct SheetPanel {
  std::string title;
  image::ImageRGBA8 picture;
  std::string caption;  // may hold several lines
};

// Throws spec::Error when the panels differ in size or there are none.
image::ImageRGBA8 composeSheet(const std::vector<SheetPanel>& panels, uint32_t columns);

}  // namespace spec::cli

#pragma once
// The benchmark's figures drawn as PNG plots by the tool itself: axes with
// tick labels (linear or log10), one coloured polyline per series with a
// legend, and stacked bars for the cost of each pass.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/image/image.h"
#include "samples/bench/bench_results.h"

namespace spec::cli {

struct PlotSeries {
  std::string name;
  std::vector<glm::dvec2> points;  // drawn in the given order
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  bool logX = false, logY = false;
  std::vector<PlotSeries> series;
};

// 900x560 RGBA; points that are not finite (or not positive on a log axis) are skipped.
image::ImageRGBA8 drawLinePlot(const LinePlot& plot);

struct BarStack {
  std::string name;                            // under the bar
  std::vector<std::pair<std::string, double>> parts;  // bottom to top
};

// One bar per stack, parts coloured by name (same name, same colour).
image::ImageRGBA8 drawStackedBars(const std::string& title, const std::string& yLabel,
                                  const std::vector<BarStack>& bars);

// The three plots of `specular bench`, from its results: file name and image.
std::vector<std::pair<std::string, image::ImageRGBA8>> benchPlots(const bench::Results& results);

}  // namespace spec::cli

#include "samples/specular/bench_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "samples/specular/sheet_text.h"

namespace spec::cli {
namespace {

constexpr int kWidth = 900, kHeight = 560;
constexpr int kLeft = 90, kRight = 230, kTop = 40, kBottom = 60;  // plot area margins; legend on the right
const glm::u8vec4 kWhite(255, 255, 255, 255), kBlack(0, 0, 0, 255), kGrid(225, 225, 225, 255);
const glm::u8vec4 kPalette[] = {{31, 119, 180, 255}, {214, 39, 40, 255},  {44, 160, 44, 255},
                                {148, 103, 189, 255}, {255, 127, 14, 255}, {140, 86, 75, 255},
                                {227, 119, 194, 255}, {23, 190, 207, 255}, {127, 127, 127, 255}};

glm::u8vec4 color(size_t i) { return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]; }

void fillRect(image::ImageRGBA8& img, int x0, int y0, int x1, int y1, glm::u8vec4 c) {
  for (int y = std::max(0, std::min(y0, y1)); y <= std::min(int(img.height) - 1, std::max(y0, y1)); ++y)
    for (int x = std::max(0, std::min(x0, x1)); x <= std::min(int(img.width) - 1, std::max(x0, x1)); ++x)
      img.at(uint32_t(x), uint32_t(y)) = c;
}

void drawLine(image::ImageRGBA8& img, glm::dvec2 a, glm::dvec2 b, glm::u8vec4 c) {
  const int steps = int(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const glm::dvec2 p = a + (b - a) * (double(i) / steps);
    fillRect(img, int(p.x), int(p.y), int(p.x) + 1, int(p.y) + 1, c);
  }
}

std::string tickText(double v) {
  char text[32];
  if (v != 0.0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3)) std::snprintf(text, sizeof(text), "%.0e", v);
  else std::snprintf(text, sizeof(text), "%g", v);
  // A trailing space: stb_easy_font's last glyph lost its right stroke ("100C").
  return std::string(text) + " ";
}

// An axis: its range in (log10 when `log`) units and where the ticks go.
struct Axis {
  bool log = false;
  double lo = 0.0, hi = 1.0;
  double map(double v) const { return log ? std::log10(v) : v; }
  bool usable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      for (double e = std::floor(lo); e <= std::ceil(hi) + 1e-9; e += 1.0)
        if (e >= lo - 1e-9 && e <= hi + 1e-9) t.push_back(std::pow(10.0, e));
    } else {
      const double span = hi - lo;
      const double step = std::pow(10.0, std::floor(std::log10(span / 5.0)));
      const double nice = span / step > 25 ? 5 * step : span / step > 10 ? 2 * step : step;
      for (double v = std::ceil(lo / nice) * nice; v <= hi + 1e-9 * span; v += nice) t.push_back(v);
    }
    return t;
  }
};

Axis fitAxis(const std::vector<double>& values, bool log) {
  Axis a;
  a.log = log;
  bool any = false;
  for (double v : values) {
    if (!a.usable(v)) continue;
    const double m = a.map(v);
    a.lo = any ? std::min(a.lo, m) : m;
    a.hi = any ? std::max(a.hi, m) : m;
    any = true;
  }
  if (!any) return Axis{log, 0.0, 1.0};
  if (!log) a.lo = std::min(a.lo, 0.0);
  if (a.hi - a.lo < 1e-12) a.hi = a.lo + (log ? 1.0 : std::max(1.0, std::abs(a.lo)));
  const double pad = 0.05 * (a.hi - a.lo);
  if (log) a.lo -= pad;
  a.hi += pad;
  return a;
}

void frame(image::ImageRGBA8& img, const std::string& title, const std::string& xLabel, const std::string& yLabel) {
  drawText(img, kLeft, 12, title, kBlack, 2);
  drawText(img, kLeft + (kWidth - kLeft - kRight) / 2 - int(xLabel.size()) * 3, kHeight - 22, xLabel, kBlack);
  drawText(img, 8, kTop - 14, yLabel, kBlack);
}

}  // namespace

image::ImageRGBA8 drawLinePlot(const LinePlot& plot) {
  image::ImageRGBA8 img(kWidth, kHeight, kWhite);
  std::vector<double> xs, ys;
  for (const PlotSeries& s : plot.series)
    for (const glm::dvec2& p : s.points) {
      xs.push_back(p.x);
      ys.push_back(p.y);
    }
  const Axis ax = fitAxis(xs, plot.logX), ay = fitAxis(ys, plot.logY);
  const int x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
  auto toPixel = [&](glm::dvec2 p) {
    return glm::dvec2(x0 + (ax.map(p.x) - ax.lo) / (ax.hi - ax.lo) * (x1 - x0),
                      y0 - (ay.map(p.y) - ay.lo) / (ay.hi - ay.lo) * (y0 - y1));
  };
  for (double t : ax.ticks()) {
    const int x = int(toPixel({t, ay.log ? std::pow(10.0, ay.lo) : ay.lo}).x);
    fillRect(img, x, y1, x, y0, kGrid);
    drawText(img, x - 10, y0 + 6, tickText(t), kBlack);
  }
  for (double t : ay.ticks()) {
    const int y = int(toPixel({ax.log ? std::pow(10.0, ax.lo) : ax.lo, t}).y);
    fillRect(img, x0, y, x1, y, kGrid);
    drawText(img, 8, y - 4, tickText(t), kBlack);
  }
  fillRect(img, x0, y0, x1, y0, kBlack);
  fillRect(img, x0, y1, x0, y0, kBlack);
  for (size_t s = 0; s < plot.series.size(); ++s) {
    const PlotSeries& series = plot.series[s];
    bool havePrevious = false;
    glm::dvec2 previous{0.0};
    for (const glm::dvec2& p : series.points) {
      if (!ax.usable(p.x) || !ay.usable(p.y)) continue;
      const glm::dvec2 q = toPixel(p);
      if (havePrevious) drawLine(img, previous, q, color(s));
      fillRect(img, int(q.x) - 2, int(q.y) - 2, int(q.x) + 2, int(q.y) + 2, color(s));
      previous = q;
      havePrevious = true;
    }
    const int ly = kTop + 16 * int(s);
    fillRect(img, x1 + 14, ly, x1 + 26, ly + 8, color(s));
    drawText(img, x1 + 32, ly, series.name, kBlack);
  }
  frame(img, plot.title, plot.xLabel + (plot.logX ? " (log)" : ""), plot.yLabel + (plot.logY ? " (log)" : ""));
  return img;
}

image::ImageRGBA8 drawStackedBars(const std::string& title, const std::string& yLabel,
                                  const std::vector<BarStack>& bars) {
  image::ImageRGBA8 img(kWidth, kHeight, kWhite);
  std::vector<std::string> names;
  double top = 0.0;
  for (const BarStack& bar : bars) {
    double sum = 0.0;
    for (const auto& [name, value] : bar.parts) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
      sum += std::max(0.0, value);
    }
    top = std::max(top, sum);
  }
  const Axis ay = fitAxis({0.0, top}, false);
  const int x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
  auto toY = [&](double v) { return int(y0 - (v - ay.lo) / (ay.hi - ay.lo) * (y0 - y1)); };
  for (double t : ay.ticks()) {
    fillRect(img, x0, toY(t), x1, toY(t), kGrid);
    drawText(img, 8, toY(t) - 4, tickText(t), kBlack);
  }
  const int slot = bars.empty() ? 1 : (x1 - x0) / int(bars.size());
  for (size_t b = 0; b < bars.size(); ++b) {
    const int left = x0 + int(b) * slot + slot / 6, right = x0 + int(b + 1) * slot - slot / 6;
    double base = 0.0;
    for (const auto& [name, value] : bars[b].parts) {
      const size_t c = size_t(std::find(names.begin(), names.end(), name) - names.begin());
      fillRect(img, left, toY(base), right, toY(base + std::max(0.0, value)), color(c));
      base += std::max(0.0, value);
    }
    drawText(img, left, y0 + 6 + 12 * int(b % 2), bars[b].name, kBlack);
  }
  fillRect(img, x0, y0, x1, y0, kBlack);
  fillRect(img, x0, y1, x0, y0, kBlack);
  for (size_t c = 0; c < names.size(); ++c) {
    const int ly = kTop + 16 * int(c);
    fillRect(img, x1 + 14, ly, x1 + 26, ly + 8, color(c));
    drawText(img, x1 + 32, ly, names[c], kBlack);
  }
  frame(img, title, "variant", yLabel);
  return img;
}

std::vector<std::pair<std::string, image::ImageRGBA8>> benchPlots(const bench::Results& r) {
  std::vector<std::pair<std::string, image::ImageRGBA8>> plots;
  // Time against error: per solver and swept parameter, the solver's time
  // against the share of vertices more than 1 px off.
  LinePlot error{"Solver time against error (cloud around the unit sphere)",
                 "share of vertices > 1 px off (none plots at 1e-6)",
                 "solver ms", true, false, {}};
  std::map<std::string, PlotSeries> sweeps;
  for (const bench::Figure& f : r.figures) {
    if (f.section != "sweep" || f.metric != "solver") continue;
    const bench::Figure* share = nullptr;
    for (const bench::Figure& g : r.figures)
      if (g.section == "sweep" && g.variant == f.variant && g.scene == f.scene && g.parameterName == f.parameterName &&
          g.parameter == f.parameter && g.metric == "vertices_over_1px")
        share = &g;
    if (!share) continue;
    PlotSeries& s = sweeps[f.variant + " by " + f.parameterName];
    s.name = f.variant + " by " + f.parameterName;
    // Nothing over 1 px plots at 1e-6 so the log axis keeps it.
    s.points.push_back({std::max(share->value, 1e-6), f.value});
  }
  for (auto& [name, series] : sweeps) error.series.push_back(series);
  plots.emplace_back("time_vs_error.png", drawLinePlot(error));

  // Time against vertex count (objects around the mirror).
  LinePlot scaling{"Frame and solver time against scene vertices", "scene vertices", "ms", true, true, {}};
  std::map<std::string, PlotSeries> lines;
  for (const bench::Figure& f : r.figures) {
    if (f.section != "scaling" || f.parameterName != "vertices") continue;
    const bool around = f.scene.rfind("around", 0) == 0;
    std::string name;
    if (around && f.metric == "frame_wall") name = f.variant + " frame";
    else if (around && f.metric == "reflections") name = f.variant + " reflections pass";
    else if (f.metric == "solver") name = "solver alone";
    else continue;
    lines[name].name = name;
    lines[name].points.push_back({f.parameter, f.value});
  }
  for (auto& [name, series] : lines) {
    std::sort(series.points.begin(), series.points.end(), [](auto a, auto b) { return a.x < b.x; });
    scaling.series.push_back(series);
  }
  plots.emplace_back("time_vs_vertices.png", drawLinePlot(scaling));

  // The cost of each pass per variant on the frame section's scene.
  std::vector<BarStack> bars;
  for (const bench::Figure& f : r.figures) {
    if (f.section != "pass") continue;
    auto bar = std::find_if(bars.begin(), bars.end(), [&](const BarStack& b) { return b.name == f.variant; });
    if (bar == bars.end()) {
      bars.push_back({f.variant, {}});
      bar = bars.end() - 1;
    }
    bar->parts.emplace_back(f.metric, f.value);
  }
  // The exact method's module passes split its "reflections": show the split, once.
  for (BarStack& bar : bars) {
    const bool split = std::any_of(bar.parts.begin(), bar.parts.end(),
                                   [](const auto& part) { return part.first.rfind("module ", 0) == 0; });
    if (split)
      bar.parts.erase(std::remove_if(bar.parts.begin(), bar.parts.end(),
                                     [](const auto& part) { return part.first == "reflections"; }),
                      bar.parts.end());
  }
  plots.emplace_back("pass_cost.png", drawStackedBars("Cost of each pass (own submission, wall time)", "ms", bars));
  return plots;
}

}  // namespace spec::cli

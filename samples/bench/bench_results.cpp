#include "samples/bench/bench_results.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace spec::bench {

const Figure* Results::find(const std::string& section, const std::string& variant,
                            const std::string& metric, const std::string& scene) const {
  for (const Figure& f : figures)
    if (f.section == section && f.variant == variant && f.metric == metric &&
        (scene.empty() || f.scene == scene))
      return &f;
  return nullptr;
}

namespace {

// JSON has no NaN or infinity: such a figure is null.
nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  char text[64];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

}  // namespace

std::string resultsJson(const Results& r) {
  nlohmann::json doc;
  doc["machine"] = {{"host", r.machine.host},     {"cpu", r.machine.cpu},
                    {"cores", r.machine.cores},   {"device", r.machine.device},
                    {"driver", r.machine.driver}, {"vulkan", r.machine.vulkan}};
  doc["command"] = r.command;
  doc["quick"] = r.quick;
  doc["repeats"] = r.repeats;
  doc["statistic"] = "median of the repeats after one warm-up run; variants interleaved";
  nlohmann::json figures = nlohmann::json::array();
  for (const Figure& f : r.figures) {
    nlohmann::json row = {{"section", f.section}, {"variant", f.variant}, {"scene", f.scene},
                          {"metric", f.metric},   {"value", number(f.value)}, {"unit", f.unit}};
    if (!f.parameterName.empty()) row["parameter"] = {{"name", f.parameterName}, {"value", number(f.parameter)}};
    figures.push_back(std::move(row));
  }
  doc["figures"] = std::move(figures);
  return doc.dump(1) + "\n";
}

std::string resultsCsv(const Results& r) {
  std::string csv = std::string(kCsvHeader) + "\n";
  for (const Figure& f : r.figures) {
    csv += csvField(f.section) + "," + csvField(f.variant) + "," + csvField(f.scene) + "," +
           csvField(f.parameterName) + "," + (f.parameterName.empty() ? "" : csvNumber(f.parameter)) +
           "," + csvField(f.metric) + "," + csvNumber(f.value) + "," + csvField(f.unit) + "\n";
  }
  return csv;
}

}  // namespace spec::bench

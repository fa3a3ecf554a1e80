#include "tests/passes/tolerances.h"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"

namespace spec::passes_test {

namespace {

// Baked in by tests/passes/CMakeLists.txt, so the file is found from any
// working directory.
std::filesystem::path tolerancePath() { return SPECULAR_PASSES_TOLERANCES; }

nlohmann::json readFile() {
  const std::filesystem::path path = tolerancePath();
  std::ifstream in(path);
  if (!in) fail(path.string(), "cannot be opened");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    fail(path.string(), std::string("is not valid JSON: ") + e.what());
  }
}

// Every tolerance is {"value": number, "why": "..."}.
double valueAt(const nlohmann::json& json, const std::string& where) {
  const nlohmann::json* node = &json;
  std::string key;
  for (size_t start = 0; start <= where.size();) {
    const size_t end = std::min(where.find('/', start), where.size());
    key = where.substr(start, end - start);
    if (!node->is_object() || !node->contains(key))
      fail(tolerancePath().string(), "missing entry '" + where + "'");
    node = &(*node)[key];
    start = end + 1;
  }
  if (!node->contains("value") || !(*node)["value"].is_number() || !node->contains("why"))
    fail(tolerancePath().string(), "entry '" + where + "' needs a numeric value and a why");
  return (*node)["value"].get<double>();
}

}  // namespace

Tolerances loadTolerances() {
  const nlohmann::json json = readFile();
  Tolerances t;
  t.size = unsigned(valueAt(json, "image_size"));
  t.envMapFaceSize = unsigned(valueAt(json, "envmap_face_size"));
  return t;
}


double passGuardBound(const std::string& name) {
  return valueAt(readFile(), "pass_guards/" + name);
}

SceneTolerance sceneTolerance(const std::string& scene) {
  const nlohmann::json json = readFile();
  SceneTolerance t;
  const std::string base = "scenes/" + scene + "/";
  t.exactMeanAbsErrorMax = valueAt(json, base + "exact_mae_max");
  t.minReflectorPixels = valueAt(json, base + "min_reflector_pixels");
  if (json["scenes"][scene].contains("envmap_over_exact_min"))
    t.envMapOverExactMin = valueAt(json, base + "envmap_over_exact_min");
  return t;
}

}  // namespace spec::passes_test

#pragma once
// The benchmark's figures as rows (section, variant, the parameters of the
// point, the metric, its value and unit), and the machine they were measured
// on, written as one JSON document and one CSV table.
#include <string>
#include <vector>

namespace spec::bench {

struct Figure {
  std::string section;  // "frame", "pass", "sweep", "scaling", "rules"
  std::string variant;  // "exact", "envmap 128", ... or the rule and "on"/"off"
  std::string scene;    // "builtin", a file name, "cloud 100000", ...
  double parameter = 0.0;        // the swept value (tolerance, vertex count), else 0
  std::string parameterName;     // "tolerance_px", "max_iterations", "vertices", ""
  std::string metric;   // "wall", "solver", "p95_iterations", ...
  double value = 0.0;
  std::string unit;     // "ms", "ns/vertex", "share", "iterations", "ratio"
};

struct Machine {
  std::string host;    // uname: system, release, machine
  std::string cpu;     // /proc/cpuinfo model name
  unsigned cores = 0;  // hardware threads
  std::string device;  // Vulkan device name
  std::string driver;  // driver name and info (VK_KHR_driver_properties), or its version number
  std::string vulkan;  // API version
};

struct Results {
  Machine machine;
  std::string command;  // how the run was started
  bool quick = false;
  int repeats = 0;      // runs per figure (the median is reported)
  std::vector<Figure> figures;

  void add(Figure figure) { figures.push_back(std::move(figure)); }
  // The first figure that matches, or nullptr.
  const Figure* find(const std::string& section, const std::string& variant,
                     const std::string& metric, const std::string& scene = "") const;
};

std::string resultsJson(const Results& results);
// Header: section,variant,scene,parameter_name,parameter,metric,value,unit
std::string resultsCsv(const Results& results);
inline constexpr const char* kCsvHeader = "section,variant,scene,parameter_name,parameter,metric,value,unit";

}  // namespace spec::bench

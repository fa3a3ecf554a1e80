// specular bench: run time against error for every reflection method, the
// cost of each pass, scaling with the scene's vertices and the skipping rules
// on and off (samples/bench/bench_suite.h), written as DIR/results.json,
// DIR/results.csv and PNG plots, with a short table on stdout.
#include <sys/stat.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <unistd.h>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "engine/image/png_io.h"
#include "samples/bench/bench_suite.h"
#include "samples/specular/bench_plots.h"
#include "samples/specular/commands.h"
#include "samples/specular/gpu_session.h"
#include "samples/specular/output_paths.h"
#include "samples/specular/scene_options.h"

namespace spec::cli {
namespace {

const char* kBenchHelp =
    "usage: specular bench [options] --out DIR\n"
    "\n"
    "Measures run time against error: every reflection method on the scene (per-pass cost,\n"
    "whole-frame time, image error against the Embree reference over the reflector), the\n"
    "solvers' tolerance and iteration sweeps, scaling from 1k to 1M scene vertices, and\n"
    "the skipping rules on and off. Every figure is the median of repeated runs after a\n"
    "warm-up, the variants taken in turn. Writes DIR/results.json, DIR/results.csv,\n"
    "DIR/time_vs_error.png, DIR/time_vs_vertices.png and DIR/pass_cost.png.\n"
    "\n"
    "options:\n"
    "%s"
    "  --size WxH             image size (default 512x512, at most 2048 a side)\n"
    "  --quick                fewer points, smaller clouds and scenes (a smoke run)\n"
    "  --repeats N            runs per figure, 1..99 (default 5, with --quick 3)\n"
    "  --rules-only           the skipping rules on and off alone\n"
    "  --out DIR              the folder for the results (created if missing; required)\n"
    "  --device N             Vulkan device index (default: $SPECULAR_DEVICE, else the first suitable)\n";

const char* kOutputs[] = {"results.json", "results.csv", "time_vs_error.png", "time_vs_vertices.png",
                          "pass_cost.png"};

void writeText(const std::string& path, const std::string& text) {
  image::writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream file(temporary, std::ios::binary);
    file << text;
    file.close();
    if (!file) fail(path, "could not write the file");
  });
}

// The folder exists (made here when missing: `made`) and each output in it
// may be written. Throws UsageError naming --out.
void prepareFolder(const std::string& folder, bool& made) {
  struct stat info{};
  made = false;
  if (stat(folder.c_str(), &info) == 0) {
    if (!S_ISDIR(info.st_mode)) throw UsageError("--out " + folder + ": exists and is not a folder");
  } else {
    if (mkdir(folder.c_str(), 0777) != 0)
      throw UsageError("--out " + folder + ": cannot create the folder (" + std::strerror(errno) + ")");
    made = true;
  }
  std::vector<PathOption> outputs;
  for (const char* name : kOutputs) outputs.push_back({"--out", folder + "/" + name});
  try {
    checkOutputPaths(outputs);
  } catch (...) {
    if (made) rmdir(folder.c_str());
    throw;
  }
}

void printTable(const bench::Results& r) {
  std::printf("\n%-22s %9s %9s %9s %9s %8s %10s\n", "frame (median ms)", "frame", "forward", "reflect",
              "readback", "/ none", "img err");
  std::vector<std::string> variants;
  for (const bench::Figure& f : r.figures)
    if (f.section == "frame" && f.metric == "frame_wall") variants.push_back(f.variant);
  for (const std::string& v : variants) {
    auto value = [&](const std::string& section, const std::string& metric) {
      const bench::Figure* f = r.find(section, v, metric);
      return f ? f->value : 0.0;
    };
    std::printf("%-22s %9.2f %9.2f %9.2f %9.2f %8.2f %10.4f\n", v.c_str(), value("frame", "frame_wall"),
                value("pass", "forward"), value("pass", "reflections"), value("pass", "readback"),
                v == "none" ? 1.0 : value("frame", "frame_wall_over_none"), value("frame", "image_error_mean"));
  }
  for (const std::string& v : variants) {
    std::string line;
    for (const bench::Figure& f : r.figures)
      if (f.section == "pass" && f.variant == v && f.metric.rfind("module ", 0) == 0) {
        char part[80];
        std::snprintf(part, sizeof(part), "%s %.2f  ", f.metric.c_str() + 7, f.value);
        line += part;
      }
    if (!line.empty()) std::printf("  %s module passes (ms): %s\n", v.c_str(), line.c_str());
  }
  for (const char* metric : {"frame_wall_over_envmap_128", "frame_wall_over_embree_all_threads",
                             "frame_wall_over_embree_1_thread"})
    if (const bench::Figure* f = r.find("frame", "exact", metric)) std::printf("exact %s: %.2f\n", metric, f->value);
  if (const bench::Figure* f = r.find("startup", "exact", "over_none"))
    std::printf("start-up of a one-frame exact render, beyond none: %.0f ms\n", f->value);
  std::printf("\n%-28s %10s %12s\n", "scaling", "exact/none", "solver ms");
  for (const bench::Figure& f : r.figures)
    if (f.section == "scaling" && f.metric == "frame_wall_over_none") std::printf("%-28s %10.2f\n", f.scene.c_str(), f.value);
  for (const bench::Figure& f : r.figures)
    if (f.section == "scaling" && f.metric == "solver") std::printf("%-28s %10s %12.2f\n", f.scene.c_str(), "", f.value);
  std::printf("\n%-34s %12s %10s %10s\n", "solver at defaults", "ns/vertex", "> 1 px", "iterations");
  for (const bench::Figure& f : r.figures) {
    const bool defaults = f.section == "sweep" && f.parameterName == "tolerance_px" && f.parameter == 0.25;
    if ((defaults || f.section == "solver") && f.metric == "solver_per_vertex") {
      auto other = [&](const char* metric) {
        for (const bench::Figure& g : r.figures)
          if (g.section == f.section && g.variant == f.variant && g.parameterName == f.parameterName &&
              g.parameter == f.parameter && g.metric == metric && g.scene == f.scene)
            return g.value;
        return 0.0;
      };
      std::printf("%-34s %12.1f %9.4f%% %10.2f\n", (f.variant + " " + f.scene).c_str(), f.value,
                  100.0 * other("vertices_over_1px"), other("mean_iterations"));
    }
  }
  bool rulesHeader = false;
  for (const bench::Figure& f : r.figures) {
    if (f.section != "rules" || f.metric.rfind("saving", 0) != 0) continue;
    if (!rulesHeader) std::printf("\n%-48s %-22s %8s\n", "skipping rule (scene)", "saving of", "");
    rulesHeader = true;
    const std::string of = f.metric == "saving" ? (f.unit == "share of start-up" ? "start-up" : "frame")
                                                : f.metric.substr(7);
    std::printf("%-48s %-22s %7.1f%%\n", (f.variant + " (" + f.scene + ")").c_str(), of.c_str(), 100.0 * f.value);
  }
}

}  // namespace

int runBench(const std::vector<std::string>& argv) {
  std::vector<std::string> valueOptions = sceneOptionNames();
  for (const char* name : {"--size", "--repeats", "--out", "--device"}) valueOptions.push_back(name);
  const Arguments args(argv, valueOptions, {"--quick", "--rules-only", "--help"});
  if (args.has("--help")) {
    std::printf(kBenchHelp, sceneOptionsHelp().c_str());
    return 0;
  }
  if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument (see --help)");
  const bool quick = args.has("--quick");
  const glm::uvec2 size = args.size("--size", 2048).value_or(quick ? glm::uvec2(256, 256) : glm::uvec2(512, 512));
  const int repeats = int(args.integer("--repeats", 1, 99).value_or(quick ? 3 : 5));
  args.integer("--device", 0, 64);
  const std::optional<std::string> folder = args.text("--out");
  if (!folder || folder->empty()) throw UsageError("--out DIR: required (the folder for the results)");

  const scene::Scene scene = loadSceneFromArguments(args);
  const scene::Camera camera = cameraFromArguments(args, scene);
  bool made = false;
  prepareFolder(*folder, made);
  bench::Results results;
  try {
    GpuSession gpu(args);
    bench::BenchOptions options;
    options.scene = &scene;
    options.camera = camera;
    options.sceneName = args.text("--scene").value_or("builtin");
    options.width = size.x;
    options.height = size.y;
    options.quick = quick;
    options.repeats = repeats;
    options.rulesOnly = args.has("--rules-only");
    const auto started = std::chrono::steady_clock::now();
    options.progress = [started](const std::string& line) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::printf("bench: %6.1f s  %s\n", seconds, line.c_str());
      std::fflush(stdout);
    };
    results.machine = bench::describeMachine(gpu.context());
    results.command = "specular bench";
    for (const std::string& a : argv) results.command += " " + a;
    std::printf("device: %s (%s), %u hardware threads\n", results.machine.device.c_str(),
                results.machine.driver.c_str(), results.machine.cores);
    namingSceneFile(args, [&] { bench::runBenchmark(gpu.context(), gpu.pool(), options, results); });
    gpu.finish();
    // Everything is measured before anything is written.
    const auto plots = benchPlots(results);
    writeText(*folder + "/results.json", bench::resultsJson(results));
    writeText(*folder + "/results.csv", bench::resultsCsv(results));
    for (const auto& [name, image] : plots) image::writePng(*folder + "/" + name, image);
  } catch (...) {
    if (made) {
      for (const char* name : kOutputs) unlink((*folder + "/" + name).c_str());
      rmdir(folder->c_str());
    }
    throw;
  }
  printTable(results);
  std::printf("\nwrote %s/results.json, results.csv, time_vs_error.png, time_vs_vertices.png, pass_cost.png\n",
              folder->c_str());
  return 0;
}

}  // namespace spec::cli

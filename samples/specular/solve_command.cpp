// specular solve: every scene vertex's reflection point, as a CSV and a summary.
#include <algorithm>
#include <cstdio>
#include <fstream>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "reflection/solver/scene_solve.h"
#include "samples/specular/arguments.h"
#include "samples/specular/commands.h"
#include "samples/specular/gpu_session.h"
#include "samples/specular/output_paths.h"
#include "samples/specular/scene_options.h"
#include "samples/specular/solver_arguments.h"

namespace spec::cli {
namespace {

const char* kSolveHelp =
    "usage: specular solve --out FILE.csv [options]\n"
    "\n"
    "Solves, for every vertex V of the scene and the eye E, the point P on each reflector where\n"
    "the optical path |EP| + |PV| is extremal, and writes one CSV row per vertex:\n"
    "  mesh,vertex,x,y,z,px,py,pz,path_length,iterations,status\n"
    "(x,y,z the vertex and px,py,pz the point P, world space; status one of converged,\n"
    "max_iterations, no_reflection, inside, invalid_input, unstable). With several reflectors\n"
    "the rows come reflector by reflector.\n"
    "\n"
    "options:\n"
    "%s"
    "  --size WxH             the image the accuracy is measured in (default 512x512)\n"
    "%s"
    "  --cpu                  run the solver's C++ twin instead of the compute shader\n"
    "  --out FILE.csv         where to write the rows (required)\n"
    "  --validate             enable the Khronos validation layer with synchronization\n"
    "                         validation; any message fails the command\n"
    "  --device N             Vulkan device index\n";

void writeCsv(const std::string& path, const reflection::SceneSolve& solve) {
  image::writeFileAtomically(path, [&](const std::string& temporary) {
    std::ofstream csv(temporary);
    csv << "mesh,vertex,x,y,z,px,py,pz,path_length,iterations,status\n";
    char row[512];
    for (const reflection::VertexReflection& v : solve.vertices) {
      std::snprintf(row, sizeof(row), "%u,%u,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%u,%s\n", v.mesh, v.vertex,
                    v.position.x, v.position.y, v.position.z, v.point.x, v.point.y, v.point.z, v.pathLength,
                    v.iterations, reflection::solverStatusName(v.status));
      csv << row;
    }
    csv.close();
    if (!csv) fail(path, "could not write the CSV");
  });
}

void printSummary(const reflection::SceneSolve& solve, const reflection::SolverOptions& options) {
  std::vector<uint64_t> counts(reflection::kSolverStatusCount, 0);
  std::vector<uint32_t> iterations;
  iterations.reserve(solve.vertices.size());
  for (const reflection::VertexReflection& v : solve.vertices) {
    counts[uint32_t(v.status)]++;
    iterations.push_back(v.iterations);
  }
  std::printf("solved %zu vertices with %s on the %s\n", solve.vertices.size(),
              reflection::solverKindName(options.kind),
              options.device == reflection::SolverDevice::Cpu ? "CPU" : "GPU");
  for (uint32_t s = 0; s < counts.size(); ++s)
    std::printf("  %-15s %llu\n", reflection::solverStatusName(reflection::SolverStatus(s)),
                (unsigned long long)counts[s]);
  if (!iterations.empty()) {
    std::sort(iterations.begin(), iterations.end());
    double sum = 0;
    for (uint32_t i : iterations) sum += i;
    auto percentile = [&](double p) { return iterations[size_t(p * double(iterations.size() - 1))]; };
    std::printf("iterations: mean %.2f, p50 %u, p95 %u, max %u\n", sum / double(iterations.size()),
                percentile(0.5), percentile(0.95), iterations.back());
  }
  if (options.device == reflection::SolverDevice::Gpu)
    std::printf("gpu solver time %.3f ms\n", solve.gpuMilliseconds);
}

}  // namespace

int runSolve(const std::vector<std::string>& argv) {
  std::vector<std::string> valueOptions = sceneOptionNames();
  for (const std::string& name : solverValueOptionNames()) valueOptions.push_back(name);
  for (const char* name : {"--size", "--out", "--device"}) valueOptions.push_back(name);
  const Arguments args(argv, valueOptions, {"--cpu", "--validate", "--help"});
  if (args.has("--help")) {
    std::printf(kSolveHelp, sceneOptionsHelp().c_str(), solverOptionsHelp().c_str());
    return 0;
  }
  if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument (see --help)");
  const auto out = args.text("--out");
  if (!out) throw UsageError("--out: required (the CSV file to write)");
  requireExtension({"--out", *out}, {".csv"});
  checkOutputPaths({{"--out", *out}});
  const glm::uvec2 size = args.size("--size", 8192).value_or(glm::uvec2(512, 512));
  reflection::SolverOptions options = solverOptionsFromArguments(args);
  if (args.has("--cpu")) options.device = reflection::SolverDevice::Cpu;
  args.integer("--device", 0, 64);

  const scene::Scene scene = loadSceneFromArguments(args);
  const scene::Camera camera = cameraFromArguments(args, scene);

  reflection::SceneSolve solve;
  if (options.device == reflection::SolverDevice::Gpu) {
    GpuSession gpu(args);
    namingSceneFile(args, [&] {
      solve = reflection::solveScene(scene, camera, size.x, size.y, options, &gpu.context(), gpu.pool());
    });
    gpu.finish();
  } else {
    namingSceneFile(args, [&] { solve = reflection::solveScene(scene, camera, size.x, size.y, options); });
  }
  printSummary(solve, options);
  writeCsv(*out, solve);
  std::printf("wrote %s\n", out->c_str());
  return 0;
}

}  // namespace spec::cli

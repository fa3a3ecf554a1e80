// libFuzzer target: the `specular` tool's option parsing, on an argument list
// made of the input split at NUL bytes. The commands (samples/specular/*_command.cpp)
// parse and run in one function, so this drives the parse layer they are built
// from, as `render` does: spec::cli::Arguments over render's options, every typed
// getter, and the option groups (output, solver, camera) on the built-in scene.
// A nonsense argument must end in a UsageError or spec::Error (exit code 2 or 1
// with a one-line message); any other exception, a crash, or parsed values out
// of their documented range are findings.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/scene/builtin_scene.h"
#include "samples/specular/arguments.h"
#include "samples/specular/output_options.h"
#include "samples/specular/scene_options.h"
#include "samples/specular/solver_arguments.h"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "parsed arguments break their contract: %s\n", what);
    std::abort();
  }
}

std::vector<std::string> splitAtNul(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(char(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  return args;
}

bool isFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void parseLikeRender(const std::vector<std::string>& argv, const spec::scene::Scene& scene) {
  using namespace spec::cli;
  std::vector<std::string> valueOptions = sceneOptionNames();
  for (const std::string& name : outputOptionNames()) valueOptions.push_back(name);
  for (const std::string& name : solverValueOptionNames()) valueOptions.push_back(name);
  for (const char* name : {"--size", "--method", "--envmap-size", "--shadow-size", "--shadow-focus", "--bounces", "--threads", "--device"})
    valueOptions.push_back(name);
  const Arguments args(argv, valueOptions, {"--compare", "--parallax", "--cpu", "--validate", "--help"});

  const OutputOptions output = outputOptionsFromArguments(args);
  require(std::isfinite(output.toneMap.exposureEV), "exposure is not finite");
  if (auto size = args.size("--size", 8192))
    require(size->x >= 1 && size->y >= 1 && size->x <= 8192 && size->y <= 8192, "--size out of range");
  args.choice("--method", {"exact", "envmap", "none", "embree"});
  const spec::reflection::SolverOptions solver = solverOptionsFromArguments(args);
  require(solver.maxIterations >= 1 && solver.maxIterations <= 1000, "--max-iterations out of range");
  require(solver.tolerancePx > 0.0f && solver.tolerancePx <= 100.0f, "--tolerance out of range");
  if (auto faceSize = args.integer("--envmap-size", 8, 4096))
    require(*faceSize >= 8 && *faceSize <= 4096, "--envmap-size out of range");
  if (auto shadowSize = args.integer("--shadow-size", 16, 8192))
    require(*shadowSize >= 16 && *shadowSize <= 8192, "--shadow-size out of range");
  if (auto focus = args.number("--shadow-focus", 0.0f, 8.0f))
    require(*focus >= 0.0f && *focus <= 8.0f, "--shadow-focus out of range");
  args.integer("--bounces", 0, 16);
  args.integer("--threads", 0, 1024);
  args.integer("--device", 0, 64);
  const spec::scene::Camera camera = cameraFromArguments(args, scene);
  require(isFinite(camera.eye) && isFinite(camera.target) && isFinite(camera.up), "camera is not finite");
  require(camera.yfovDegrees > 0.0f && camera.yfovDegrees < 180.0f, "--fov out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spec::scene::Scene scene = spec::scene::makeBuiltinScene();
  try {
    parseLikeRender(splitAtNul(data, size), scene);
  } catch (const spec::cli::UsageError&) {
    // A usage error: exit code 2 with the message.
  } catch (const spec::Error&) {
    // A failed operation: exit code 1 with the message.
  }
  return 0;
}

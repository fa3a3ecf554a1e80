// specular: the command-line host of the engine and the reflection module.
//   specular render  ...   render a scene (rasterizer or Embree reference)
//   specular solve   ...   solve every scene vertex's reflection, write a CSV
//   specular compare ...   compare two images
//   specular bench   ...   benchmark run time against error, write results and plots
//   specular demo    ...   render the animated sample game scene
// Exit codes: 0 success, 1 a failed operation or bad input file, 2 a usage error;
// killed by SIGINT or SIGTERM it removes the file it was writing, says so, and
// dies of that signal (a shell reports 130 or 143).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/image/interrupt_cleanup.h"
#include "samples/specular/arguments.h"
#include "samples/specular/commands.h"

namespace {

const char* kUsage =
    "usage: specular <command> [options]\n"
    "\n"
    "commands:\n"
    "  render    render a scene to an EXR or PNG image\n"
    "  solve     solve the reflection of every scene vertex and write a CSV\n"
    "  compare   compare two images (error metrics and a difference image)\n"
    "  bench     benchmark run time against error (results.json, .csv and plots)\n"
    "  demo      render the animated sample game scene to numbered PNGs\n"
    "\n"
    "`specular <command> --help` describes each command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  spec::image::installInterruptCleanup("specular");
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "render") return spec::cli::runRender(args);
    if (command == "solve") return spec::cli::runSolve(args);
    if (command == "compare") return spec::cli::runCompare(args);
    if (command == "bench") return spec::cli::runBench(args);
    if (command == "demo") return spec::cli::runDemo(args);
    std::fprintf(stderr, "specular: %s: unknown command (see specular --help)\n", command.c_str());
    return 2;
  } catch (const spec::cli::UsageError& e) {
    std::fprintf(stderr, "specular %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const spec::Error& e) {
    std::fprintf(stderr, "specular %s: %s\n", command.c_str(), e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specular %s: unexpected error: %s\n", command.c_str(), e.what());
    return 1;
  }
}

#include "samples/specular/demo_window_options.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "engine/base/error.h"
#include "samples/specular/solver_arguments.h"

namespace spec::demo {
namespace {

std::vector<std::string> valueOptions() {
  std::vector<std::string> names = {"--first", "--size", "--method", "--warm-start", "--reuse-static", "--device",
                                    "--frames", "--out", "--threads"};
  for (const std::string& name : cli::solverValueOptionNames()) names.push_back(name);
  return names;
}

}  // namespace

WindowOptions windowOptions(const std::vector<std::string>& argv) {
  WindowOptions o{cli::Arguments(argv, valueOptions(), {"--window", "--compare", "--validate", "--help"})};
  const cli::Arguments& args = o.arguments;
  o.help = args.has("--help");
  if (!args.positional().empty()) throw cli::UsageError(args.positional()[0] + ": unexpected argument (see --help)");
  for (const char* name : {"--frames", "--out", "--compare", "--threads"})
    if (args.has(name)) throw cli::UsageError(std::string(name) + ": --window shows frames live and writes none");
  const glm::uvec2 size = args.size("--size", 4096).value_or(glm::uvec2(o.width, o.height));
  o.width = size.x;
  o.height = size.y;
  o.first = uint32_t(args.integer("--first", 0, 1000000).value_or(0));
  o.method = parseDemoMethod(args.choice("--method", {"exact", "envmap", "none"}).value_or("exact"));
  o.demo.solver = cli::solverOptionsFromArguments(args);
  o.demo.warmStart = args.choice("--warm-start", {"on", "off"}).value_or("on") == "on";
  o.demo.reuseStaticSolutions = args.choice("--reuse-static", {"on", "off"}).value_or("on") == "on";
  args.integer("--device", 0, 64);
  return o;
}

const char* windowHelp() {
  return "usage: specular demo --window [--first K] [--size WxH] [--method exact|envmap|none]\n"
         "                      [--warm-start on|off] [--reuse-static on|off] [--validate] [--device N]\n"
         "\n"
         "Shows the demo live in a window (GLFW; needs a display). Keys: arrows orbit the camera,\n"
         "W/S zoom, C back to the demo's camera path, Space pause, N step one frame while paused,\n"
         "1/2/3 or M exact / envmap / none, Esc or Q quit. The frame time is in the window title.\n";
}

void requireDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wayland || !*wayland))
    fail("--window", "no display (DISPLAY and WAYLAND_DISPLAY are unset); render headless without --window");
}

void execWindowProgram(const std::vector<std::string>& args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) fail("--window", "cannot find the running executable (" + ec.message() + ")");
  const std::string program = (self.parent_path() / "specular_demo_window").string();
  std::vector<char*> argv = {const_cast<char*>(program.c_str())};
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  ::execv(program.c_str(), argv.data());
  fail("--window", program + ": " + std::strerror(errno) + " (built without GLFW? install libglfw3-dev)");
}

}  // namespace spec::demo

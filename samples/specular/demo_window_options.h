#pragma once
// `specular demo --window`: its options, checked by `specular` before it
// starts the windowed program (specular_demo_window, beside it) and by that
// program itself, and the display check. No GLFW here: the headless tool
// links this file.
#include <string>
#include <vector>

#include "samples/demo/demo_renderer.h"
#include "samples/specular/arguments.h"

namespace spec::demo {

struct WindowOptions {
  cli::Arguments arguments;  // for the GPU session (--validate, --device)
  uint32_t width = 960;
  uint32_t height = 540;
  uint32_t first = 0;
  DemoMethod method = DemoMethod::Exact;
  DemoOptions demo;  // solver and temporal reuse
  bool help = false;
};

// Throws cli::UsageError naming the option, as the headless command does;
// --frames, --out, --compare and --threads are refused (the window writes nothing).
WindowOptions windowOptions(const std::vector<std::string>& args);
const char* windowHelp();

// Throws spec::Error("--window: no display ...") when neither DISPLAY nor
// WAYLAND_DISPLAY is set.
void requireDisplay();

// Replaces this process with specular_demo_window from the folder of the
// running executable, passing `args`; throws spec::Error when it cannot.
[[noreturn]] void execWindowProgram(const std::vector<std::string>& args);

}  // namespace spec::demo

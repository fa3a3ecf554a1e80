#pragma once
// The demo as the device tests run it: a small image, small shadow maps, and
// the solver's answers copied back every frame.
#include <cstdint>

#include "samples/demo/demo_renderer.h"

namespace spec::demo {

inline DemoOptions demoTestOptions(uint32_t width, uint32_t height, bool warmStart, bool reuseStaticSolutions) {
  DemoOptions options;
  options.width = width;
  options.height = height;
  options.shadowResolution = 128;
  options.keepSolverResults = true;
  options.warmStart = warmStart;
  options.reuseStaticSolutions = reuseStaticSolutions;
  return options;
}

}  // namespace spec::demo

// specular_demo_window: `specular demo --window`, the demo scene shown live in
// a GLFW window. Frames are rendered as the headless command renders them (on
// the Vulkan device, read back), tone mapped and drawn into the window with
// OpenGL 1.1's glDrawPixels, loaded through GLFW (no GL headers or library at
// build time). Its own executable, so that `specular` itself never needs GLFW
// or a display.
//
// Keys: arrows orbit the camera, W/S zoom, C back to the demo's camera path,
// Space pause, N step one frame while paused, 1/2/3 or M exact / envmap /
// none, Esc or Q quit. The frame time is in the window title.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "engine/base/error.h"
#include "engine/image/tonemap.h"
#include "samples/demo/demo_renderer.h"
#include "samples/demo/orbit_camera.h"
#include "samples/specular/demo_window_options.h"
#include "samples/specular/gpu_session.h"

namespace spec::demo {
namespace {

// The few OpenGL 1.1 entry points the window draws with.
constexpr unsigned kGlColorBufferBit = 0x4000, kGlRgba = 0x1908, kGlUnsignedByte = 0x1401;
struct GlFunctions {
  void (*clear)(unsigned mask) = nullptr;
  void (*viewport)(int x, int y, int width, int height) = nullptr;
  void (*rasterPos2f)(float x, float y) = nullptr;
  void (*pixelZoom)(float x, float y) = nullptr;
  void (*drawPixels)(int width, int height, unsigned format, unsigned type, const void* pixels) = nullptr;
};

template <typename F>
void load(F& function, const char* name) {
  function = reinterpret_cast<F>(glfwGetProcAddress(name));
  if (!function) fail("--window", std::string("OpenGL has no ") + name);
}

GlFunctions loadGl() {
  GlFunctions gl;
  load(gl.clear, "glClear");
  load(gl.viewport, "glViewport");
  load(gl.rasterPos2f, "glRasterPos2f");
  load(gl.pixelZoom, "glPixelZoom");
  load(gl.drawPixels, "glDrawPixels");
  return gl;
}

struct ViewerState {
  uint32_t frame = 0;
  bool paused = false;
  bool step = false;
  bool followPath = true;
  OrbitCamera orbit;
  DemoMethod method = DemoMethod::Exact;
};

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  auto& state = *static_cast<ViewerState*>(glfwGetWindowUserPointer(window));
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
    case GLFW_KEY_SPACE: state.paused = !state.paused; break;
    case GLFW_KEY_N: state.step = true; break;
    case GLFW_KEY_C: state.followPath = true; break;
    case GLFW_KEY_1: state.method = DemoMethod::Exact; break;
    case GLFW_KEY_2: state.method = DemoMethod::EnvMap; break;
    case GLFW_KEY_3: state.method = DemoMethod::None; break;
    case GLFW_KEY_M:
      state.method = state.method == DemoMethod::Exact    ? DemoMethod::EnvMap
                     : state.method == DemoMethod::EnvMap ? DemoMethod::None
                                                          : DemoMethod::Exact;
      break;
    default: break;
  }
}

// Held keys turn and zoom the orbit; the first touch leaves the camera path.
void steer(GLFWwindow* window, ViewerState& state) {
  const auto held = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
  const float yaw = 0.04f * (held(GLFW_KEY_RIGHT) - held(GLFW_KEY_LEFT));
  const float pitch = 0.03f * (held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN));
  const float zoom = 1.0f + 0.03f * (held(GLFW_KEY_S) - held(GLFW_KEY_W));
  if (yaw == 0.0f && pitch == 0.0f && zoom == 1.0f) return;
  if (state.followPath) state.orbit = orbitFrom(demoCamera(state.frame));
  state.followPath = false;
  state.orbit = moved(state.orbit, yaw, pitch, zoom);
}

struct GlfwSession {
  GlfwSession() {
    if (!glfwInit()) {
      const char* why = nullptr;
      glfwGetError(&why);
      fail("--window", std::string("GLFW cannot start: ") + (why ? why : "unknown error"));
    }
  }
  ~GlfwSession() { glfwTerminate(); }
};

void run(const WindowOptions& options) {
  GlfwSession glfw;
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(int(options.width), int(options.height), "specular demo", nullptr, nullptr);
  if (!window) fail("--window", "GLFW could not open a window with an OpenGL context");
  glfwMakeContextCurrent(window);
  glfwSwapInterval(0);
  const GlFunctions gl = loadGl();
  int width = 0, height = 0;
  glfwGetFramebufferSize(window, &width, &height);

  ViewerState state;
  state.frame = options.first;
  state.method = options.method;
  glfwSetWindowUserPointer(window, &state);
  glfwSetKeyCallback(window, onKey);

  cli::GpuSession gpu(options.arguments);
  std::map<DemoMethod, std::unique_ptr<DemoRenderer>> renderers;
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    steer(window, state);
    std::unique_ptr<DemoRenderer>& renderer = renderers[state.method];
    if (!renderer) {
      DemoOptions demo = options.demo;
      demo.method = state.method;
      demo.width = uint32_t(width);
      demo.height = uint32_t(height);
      renderer = std::make_unique<DemoRenderer>(&gpu.context(), gpu.pool(), demo);
    }
    const scene::Camera path = demoCamera(state.frame);
    const DemoFrame frame = renderer->render(state.frame, state.followPath ? path : cameraOf(state.orbit, path));
    const image::ImageRGBA8 picture = image::toneMap(frame.image, {});
    gl.viewport(0, 0, width, height);
    gl.clear(kGlColorBufferBit);
    gl.rasterPos2f(-1.0f, 1.0f);
    gl.pixelZoom(1.0f, -1.0f);  // row 0 is the top
    gl.drawPixels(int(picture.width), int(picture.height), kGlRgba, kGlUnsignedByte, picture.pixels.data());
    glfwSwapBuffers(window);
    char title[160];
    std::snprintf(title, sizeof(title), "specular demo | %s | frame %u | %.1f ms%s%s", demoMethodName(state.method),
                  state.frame, frame.wallMilliseconds, state.paused ? " | paused" : "",
                  state.followPath ? "" : " | free camera");
    glfwSetWindowTitle(window, title);
    if (!state.paused || state.step) ++state.frame;
    state.step = false;
  }
  renderers.clear();
  gpu.finish();
  glfwDestroyWindow(window);
}

}  // namespace
}  // namespace spec::demo

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  try {
    const spec::demo::WindowOptions options = spec::demo::windowOptions(args);
    if (options.help) {
      std::fputs(spec::demo::windowHelp(), stdout);
      return 0;
    }
    spec::demo::requireDisplay();
    spec::demo::run(options);
    return 0;
  } catch (const spec::cli::UsageError& e) {
    std::fprintf(stderr, "specular demo: %s\n", e.what());
    return 2;
  } catch (const spec::Error& e) {
    std::fprintf(stderr, "specular demo: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "specular demo: unexpected error: %s\n", e.what());
    return 1;
  }
}

// specular demo: the sample game scene, animated, rendered headless to
// numbered PNGs (an MP4 too when ffmpeg is installed) with per-frame times, a
// contact sheet of frames and, with --compare, comparison sheets of a few frames.
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "engine/base/error.h"
#include "engine/image/png_io.h"
#include "engine/image/tonemap.h"
#include "samples/demo/demo_renderer.h"
#include "samples/specular/commands.h"
#include "samples/specular/compare_sheet.h"
#include "samples/specular/compare_sheet_render.h"
#include "samples/specular/demo_outputs.h"
#include "samples/specular/demo_window_options.h"
#include "samples/specular/gpu_session.h"
#include "samples/specular/output_paths.h"
#include "samples/specular/solver_arguments.h"

namespace spec::cli {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kMaxSide = 4096;
constexpr int64_t kMaxFrames = 10000;
constexpr int64_t kMaxFirst = 1000000;
constexpr uint32_t kContactFrames = 8;

const char* kDemoHelp =
    "usage: specular demo [options]\n"
    "\n"
    "Renders the sample game scene, animated: a shiny kettle on a table with a chrome sphere\n"
    "and a concave bowl, a figure and small objects moving round it (one rolling up to touch\n"
    "the kettle), a moving light and a camera walking round the room. Frame K is a pure\n"
    "function of K, so any frame can be rendered alone, by any method. Writes DIR/frame_K.png\n"
    "per frame (K with 5 digits), DIR/contact_sheet.png, and DIR/demo.mp4 when ffmpeg is on\n"
    "PATH; prints each frame's time and the median, 95th percentile and maximum.\n"
    "\n"
    "options:\n"
    "  --frames N             how many frames, 1..10000 (default 48)\n"
    "  --first K              the first frame's number, 0..1000000 (default 0; 30 frames a second)\n"
    "  --size WxH             image size in pixels (default 640x360, at most 4096 a side)\n"
    "  --method exact|envmap|none|embree\n"
    "                         exact: reflected scene vertices (default); envmap: a cube map\n"
    "                         from each reflector's centre; none: no reflections; embree:\n"
    "                         the CPU reference\n"
    "  --out DIR              the folder for the outputs (default out/demo; created when its\n"
    "                         parent exists)\n"
    "  --compare              also write DIR/compare_K.png for the first, middle and last frame:\n"
    "                         exact, envmap and reference side by side, as render --compare\n"
    "  --window               show the demo live in a window instead (needs a display;\n"
    "                         `specular demo --window --help` lists its keys)\n"
    "%s"
    "  --warm-start on|off    exact: start each vertex's solve from its last frame's answer\n"
    "                         where still valid (default on)\n"
    "  --reuse-static on|off  exact: reuse the last solution of a reflector nothing around\n"
    "                         moved for (default on)\n"
    "  --threads N            embree: CPU threads, 0 = all cores (default 0)\n"
    "  --validate             enable the Khronos validation layer with synchronization\n"
    "                         validation; any message fails the command\n"
    "  --device N             Vulkan device index (default: $SPECULAR_DEVICE, else the first suitable)\n";

std::string frameName(const std::string& folder, const char* prefix, uint32_t frame) {
  char name[64];
  std::snprintf(name, sizeof(name), "%s_%05u.png", prefix, frame);
  return (fs::path(folder) / name).string();
}

// The frames --compare and the contact sheet show: evenly spread over the run.
std::vector<uint32_t> spreadFrames(uint32_t first, uint32_t count, uint32_t wanted) {
  std::vector<uint32_t> frames;
  const uint32_t n = std::min(count, wanted);
  for (uint32_t i = 0; i < n; ++i) frames.push_back(first + (n == 1 ? 0 : uint32_t(uint64_t(i) * (count - 1) / (n - 1))));
  return frames;
}

struct DemoPlan {
  uint32_t first = 0;
  uint32_t frames = 0;
  demo::DemoOptions options;
  std::string folder;
  bool compare = false;
  std::vector<uint32_t> contactFrames;
  std::vector<uint32_t> compareFrames;
  std::vector<PathOption> outputs;
};

DemoPlan planFromArguments(const Arguments& args) {
  DemoPlan plan;
  plan.frames = uint32_t(args.integer("--frames", 1, kMaxFrames).value_or(48));
  plan.first = uint32_t(args.integer("--first", 0, kMaxFirst).value_or(0));
  const glm::uvec2 size = args.size("--size", kMaxSide).value_or(glm::uvec2(640, 360));
  plan.options.width = size.x;
  plan.options.height = size.y;
  plan.options.method =
      demo::parseDemoMethod(args.choice("--method", {"exact", "envmap", "none", "embree"}).value_or("exact"));
  plan.options.solver = solverOptionsFromArguments(args);
  plan.options.embreeThreads = int(args.integer("--threads", 0, 1024).value_or(0));
  plan.options.warmStart = args.choice("--warm-start", {"on", "off"}).value_or("on") == "on";
  plan.options.reuseStaticSolutions = args.choice("--reuse-static", {"on", "off"}).value_or("on") == "on";
  args.integer("--device", 0, 64);
  plan.compare = args.has("--compare");
  if (plan.compare && std::max(size.x, size.y) > kMaxSide / 2)
    throw UsageError("--size: --compare renders three methods per sheet; at most " +
                     std::to_string(kMaxSide / 2) + " a side");
  plan.folder = args.text("--out").value_or("out/demo");
  prepareOutputFolder("--out", plan.folder);
  for (uint32_t k = plan.first; k < plan.first + plan.frames; ++k)
    plan.outputs.push_back({"--out", frameName(plan.folder, "frame", k)});
  plan.outputs.push_back({"--out", (fs::path(plan.folder) / "contact_sheet.png").string()});
  plan.contactFrames = spreadFrames(plan.first, plan.frames, kContactFrames);
  if (plan.compare) {
    plan.compareFrames = spreadFrames(plan.first, plan.frames, 3);
    for (uint32_t k : plan.compareFrames) plan.outputs.push_back({"--compare", frameName(plan.folder, "compare", k)});
  }
  if (ffmpegOnPath()) plan.outputs.push_back({"--out", (fs::path(plan.folder) / "demo.mp4").string()});
  checkOutputPaths(plan.outputs);
  return plan;
}

void printSummary(const std::vector<double>& times, const char* method) {
  std::printf("%s: %zu frames, frame time median %.1f ms, p95 %.1f ms, max %.1f ms\n", method, times.size(),
              demo::percentile(times, 50.0), demo::percentile(times, 95.0), demo::percentile(times, 100.0));
}

// The exact method's solve on the GPU (the module's first two timestamps) and
// what temporal reuse did, or nothing for the other methods.
std::string solveText(const demo::DemoFrame& frame, std::vector<double>& solveTimes) {
  for (const gpu::PassTime& pass : frame.passTimes) {
    if (pass.name != "solve") continue;
    solveTimes.push_back(pass.milliseconds);
    char text[160];
    std::snprintf(text, sizeof(text), " (solve %.1f ms; reflectors on screen %u: solved %u, warm %u, reused %u)",
                  pass.milliseconds, frame.stats.reflectorsOnScreen, frame.stats.solvedReflectors,
                  frame.stats.warmStartedReflectors, frame.stats.reusedReflectors);
    return text;
  }
  return "";
}

}  // namespace

int runDemo(const std::vector<std::string>& argv) {
  std::vector<std::string> valueOptions = {"--frames", "--first", "--size",  "--method",      "--out",
                                           "--threads", "--device", "--warm-start", "--reuse-static"};
  for (const std::string& name : solverValueOptionNames()) valueOptions.push_back(name);
  if (std::find(argv.begin(), argv.end(), "--window") != argv.end()) {
    const demo::WindowOptions window = demo::windowOptions(argv);  // usage errors first
    if (window.help) {
      std::fputs(demo::windowHelp(), stdout);
      return 0;
    }
    demo::requireDisplay();
    std::fflush(stdout);
    demo::execWindowProgram(argv);
  }
  const Arguments args(argv, valueOptions, {"--compare", "--validate", "--help"});
  if (args.has("--help")) {
    std::printf(kDemoHelp, solverOptionsHelp().c_str());
    return 0;
  }
  if (!args.positional().empty()) throw UsageError(args.positional()[0] + ": unexpected argument (see --help)");
  // Every option and output path is checked before any work.
  const DemoPlan plan = planFromArguments(args);
  const bool embree = plan.options.method == demo::DemoMethod::Embree;
  std::printf("demo: frames %u..%u, %ux%u, method %s, out %s\n", plan.first, plan.first + plan.frames - 1,
              plan.options.width, plan.options.height, demo::demoMethodName(plan.options.method),
              plan.folder.c_str());

  std::optional<GpuSession> gpu;
  if (!embree || plan.compare) gpu.emplace(args);
  std::vector<double> times, solveTimes;
  std::vector<SheetPanel> contact;
  {
    demo::DemoRenderer renderer(embree ? nullptr : &gpu->context(), embree ? VK_NULL_HANDLE : gpu->pool(),
                                plan.options);
    for (uint32_t k = plan.first; k < plan.first + plan.frames; ++k) {
      const demo::DemoFrame frame = renderer.render(k);
      times.push_back(frame.wallMilliseconds);
      const image::ImageRGBA8 picture = image::toneMap(frame.image, {});
      image::writePng(frameName(plan.folder, "frame", k), picture);
      std::printf("frame %u: %.1f ms%s\n", k, frame.wallMilliseconds, solveText(frame, solveTimes).c_str());
      for (uint32_t c : plan.contactFrames)
        if (c == k) contact.push_back({"frame " + std::to_string(k), picture, formatMilliseconds(frame.wallMilliseconds)});
    }
  }
  if (gpu) gpu->finish();
  printSummary(times, demo::demoMethodName(plan.options.method));
  if (!solveTimes.empty())
    std::printf("solve (GPU): median %.1f ms, p95 %.1f ms, max %.1f ms\n", demo::percentile(solveTimes, 50.0),
                demo::percentile(solveTimes, 95.0), demo::percentile(solveTimes, 100.0));
  const std::string sheet = (fs::path(plan.folder) / "contact_sheet.png").string();
  image::writePng(sheet, composeSheet(contact, 4));
  std::printf("wrote %s and %u frames %s\n", sheet.c_str(), plan.frames,
              frameName(plan.folder, "frame", plan.first).c_str());
  if (ffmpegOnPath()) {
    const std::string video = (fs::path(plan.folder) / "demo.mp4").string();
    encodeVideo(plan.folder, plan.first, video);
    std::printf("wrote %s\n", video.c_str());
  } else {
    std::printf("no ffmpeg on PATH: no MP4 (apt-get install ffmpeg)\n");
  }
  if (plan.compare) {
    for (uint32_t k : plan.compareFrames) {
      demo::DemoScene posed = demo::makeDemoScene();
      demo::poseDemoScene(posed, k);
      std::printf("-- compare frame %u\n", k);
      OutputOptions output;
      output.imagePath = frameName(plan.folder, "compare", k);
      renderCompareSheet(args, *gpu, posed.scene, posed.scene.cameras.at(0),
                         demo::demoRenderOptions(plan.options, posed), output);
    }
    gpu->finish();
  }
  return 0;
}

}  // namespace spec::cli

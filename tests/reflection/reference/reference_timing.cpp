// Measures the reference's frame time on the built-in scene:
//   specular_reference_timing [--scene builtin|sphere] [--size N] [--threads T] [--bounces B]
//                             [--repeat R] [--out image.exr|.png] [--progress]
// Renders the built-in scene (or the mirror-sphere scene) from its first
// camera; prints the BVH build time and the best and median frame time of R
// renders.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "engine/image/png_io.h"
#include "engine/scene/builtin_scene.h"
#include "reflection/reference/reference_renderer.h"

namespace {

int parseCount(const std::string& flag, const char* value, int minimum) {
  char* end = nullptr;
  const long parsed = value ? std::strtol(value, &end, 10) : 0;
  if (!value || *end != '\0' || parsed < minimum || parsed > 1 << 16)
    spec::fail(flag, std::string("needs an integer >= ") + std::to_string(minimum));
  return int(parsed);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    spec::reference::ReferenceOptions options;
    options.width = options.height = 512;
    options.progress = false;
    int repeat = 5;
    std::string out;
    std::string sceneName = "builtin";
    for (int i = 1; i < argc; ++i) {
      const std::string flag = argv[i];
      if (flag == "--progress") {
        options.progress = true;
        continue;
      }
      const char* value = ++i < argc ? argv[i] : nullptr;
      if (flag == "--size") {
        options.width = options.height = uint32_t(parseCount(flag, value, 1));
      } else if (flag == "--threads") {
        options.threads = parseCount(flag, value, 0);
      } else if (flag == "--bounces") {
        options.bounces = parseCount(flag, value, 0);
      } else if (flag == "--repeat") {
        repeat = parseCount(flag, value, 1);
      } else if (flag == "--out" && value) {
        out = value;
      } else if (flag == "--scene" && value) {
        sceneName = value;
      } else {
        spec::fail(flag, "unknown option or missing value (use --scene, --size, --threads, --bounces, "
                         "--repeat, --out, --progress)");
      }
    }
    if (sceneName != "builtin" && sceneName != "sphere")
      spec::fail(sceneName, "unknown scene (builtin or sphere)");
    const spec::scene::Scene scene =
        sceneName == "builtin" ? spec::scene::makeBuiltinScene() : spec::scene::makeMirrorSphereScene();
    std::vector<double> frames;
    double build = 0.0;
    spec::reference::ReferenceResult result;
    for (int r = 0; r < repeat; ++r) {
      result = spec::reference::renderReference(scene, scene.cameras.at(0), options);
      frames.push_back(result.renderMilliseconds);
      build = r == 0 ? result.buildMilliseconds : std::min(build, result.buildMilliseconds);
    }
    std::sort(frames.begin(), frames.end());
    std::printf("reference %s %ux%u threads %d bounces %d: build %.1f ms, "
                "frame best %.1f ms, median %.1f ms (%d runs)\n",
                sceneName.c_str(), options.width, options.height, options.threads, options.bounces, build,
                frames.front(), frames[frames.size() / 2], repeat);
    if (!out.empty()) spec::image::writeImage(out, result.image);
    return 0;
  } catch (const spec::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

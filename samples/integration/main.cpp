// specular_integration_example: a host engine with its own Vulkan device
// renders one frame with exact reflections recorded into its own command
// buffer, writes it and prints what each pass cost.
//
//   specular_integration_example [--scene sphere|builtin] [--size WxH] [--validate]
//                                [--out FILE.png|FILE.exr]
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "engine/base/error.h"
#include "engine/image/png_io.h"
#include "engine/scene/builtin_scene.h"
#include "samples/integration/host_integration.h"

namespace {

constexpr const char* kUsage =
    "usage: specular_integration_example [--scene sphere|builtin] [--size WxH] [--validate]\n"
    "                                    [--out FILE.png|FILE.exr]\n";

struct Arguments {
  std::string scene = "sphere";
  std::string out = "integration.png";
  spec::integration::HostOptions host;
};

void parseSize(const std::string& text, uint32_t& width, uint32_t& height) {
  unsigned w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 || w > 8192 ||
      h > 8192)
    spec::fail("--size", "'" + text + "' is not WxH with 1 <= W, H <= 8192");
  width = w;
  height = h;
}

Arguments parseArguments(int argc, char** argv) {
  Arguments args;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) spec::fail(option, "needs a value");
      return argv[++i];
    };
    if (option == "--scene") args.scene = value();
    else if (option == "--size") parseSize(value(), args.host.width, args.host.height);
    else if (option == "--out") args.out = value();
    else if (option == "--validate") args.host.validation = true;
    else spec::fail(option, "unknown option");
  }
  if (args.scene != "sphere" && args.scene != "builtin")
    spec::fail("--scene", "'" + args.scene + "' is not one of sphere, builtin");
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Arguments args;
  try {
    args = parseArguments(argc, argv);
  } catch (const spec::Error& e) {
    std::fprintf(stderr, "%s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    const spec::scene::Scene scene = args.scene == "builtin" ? spec::scene::makeBuiltinScene()
                                                             : spec::scene::makeMirrorSphereScene();
    if (scene.cameras.empty()) spec::fail("scene '" + args.scene + "'", "has no camera");
    const spec::integration::HostFrame frame =
        spec::integration::renderInHostEngine(scene, scene.cameras[0], args.host);
    spec::image::writeImage(args.out, frame.image);
    std::printf("host device: %s\nwrote %s (%ux%u)\n", frame.deviceName.c_str(), args.out.c_str(),
                frame.image.width, frame.image.height);
    for (const spec::gpu::PassTime& pass : frame.passTimes)
      std::printf("  %-16s %8.3f ms\n", pass.name.c_str(), pass.milliseconds);
    if (args.host.validation) {
      std::printf("validation: %zu warnings/errors\n", frame.validationMessages.size());
      if (!frame.validationMessages.empty()) return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

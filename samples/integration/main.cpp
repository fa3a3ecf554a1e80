// specular_integration_example: the integration host draws the moving scene
// (moving_scene.h) with exact reflections recorded into its own frames, two in
// flight, and writes the frames it is asked to keep as PNGs.
//
//   specular_integration_example [--size WxH] [--frames N] [--frames-in-flight N]
//       [--keep F,F,...] [--out-dir DIR] [--no-reflections] [--still] [--validate]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "samples/integration/host_engine.h"

namespace {

constexpr const char* kUsage =
    "usage: specular_integration_example [--size WxH] [--frames N] [--frames-in-flight N]\n"
    "           [--keep F,F,...] [--out-dir DIR] [--no-reflections] [--still] [--validate]\n";

uint32_t parseCount(const std::string& option, const std::string& text, uint32_t min,
                    uint32_t max) {
  char* end = nullptr;
  const unsigned long value = std::strtoul(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-' || value < min || value > max)
    throw std::invalid_argument(option + ": '" + text + "' is not a whole number in " +
                                std::to_string(min) + ".." + std::to_string(max));
  return uint32_t(value);
}

struct Arguments {
  spec::integration::HostOptions host;
  std::string outDir = ".";
};

Arguments parseArguments(int argc, char** argv) {
  Arguments args;
  args.host.keep = {0, 20, 40, 59};
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(option + ": needs a value");
      return argv[++i];
    };
    if (option == "--size") {
      const std::string text = value();
      const size_t x = text.find('x');
      if (x == std::string::npos) throw std::invalid_argument("--size: '" + text + "' is not WxH");
      args.host.width = parseCount("--size", text.substr(0, x), 1, 8192);
      args.host.height = parseCount("--size", text.substr(x + 1), 1, 8192);
    } else if (option == "--frames") {
      args.host.frames = parseCount(option, value(), 1, 100000);
    } else if (option == "--frames-in-flight") {
      args.host.framesInFlight = parseCount(option, value(), 1, 8);
    } else if (option == "--keep") {
      args.host.keep.clear();
      const std::string list = value();
      for (size_t start = 0; start <= list.size();) {
        const size_t comma = std::min(list.find(',', start), list.size());
        args.host.keep.push_back(parseCount(option, list.substr(start, comma - start), 0, 100000));
        start = comma + 1;
      }
    } else if (option == "--out-dir") {
      args.outDir = value();
    } else if (option == "--no-reflections") {
      args.host.reflections = false;
    } else if (option == "--still") {
      args.host.still = true;
    } else if (option == "--validate") {
      args.host.validation = true;
    } else {
      throw std::invalid_argument(option + ": unknown option");
    }
  }
  return args;
}

// The host's display transform: clamp, then the sRGB curve, 8 bits.
uint8_t toSrgb8(float linear) {
  const float c = std::fmin(std::fmax(linear, 0.0f), 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(s * 255.0f));
}

void writePng(const std::string& path, const spec::integration::KeptFrame& frame) {
  std::vector<uint8_t> rgb;
  rgb.reserve(frame.pixels.size() * 3);
  for (const glm::vec4& p : frame.pixels)
    for (int c = 0; c < 3; ++c) rgb.push_back(toSrgb8(p[c]));
  const std::string partial = path + ".partial";  // never a half-written PNG under `path`
  if (!stbi_write_png(partial.c_str(), int(frame.width), int(frame.height), 3, rgb.data(),
                      int(frame.width * 3)))
    throw std::runtime_error(path + ": cannot write the PNG");
  std::filesystem::rename(partial, path);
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    const spec::integration::HostRun run = spec::integration::runHost(args.host);
    std::printf("host device: %s\n%u frames, %u in flight, %.2f ms per frame\n",
                run.deviceName.c_str(), args.host.frames, args.host.framesInFlight,
                run.milliseconds / args.host.frames);
    for (const spec::integration::KeptFrame& frame : run.frames) {
      const std::string path =
          (std::filesystem::path(args.outDir) / ("frame_" + std::to_string(frame.frame) + ".png"))
              .string();
      writePng(path, frame);
      std::printf("wrote %s\n", path.c_str());
    }
    if (args.host.validation) std::printf("validation: %zu messages\n", run.messages.size());
    return run.messages.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}

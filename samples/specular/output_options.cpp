#include "samples/specular/output_options.h"

#include <cstdio>

#include "engine/base/error.h"
#include "engine/image/png_io.h"
#include "samples/specular/output_paths.h"

namespace spec::cli {
std::vector<std::string> outputOptionNames() { return {"--out", "--out-mask", "--exposure", "--tonemap"}; }

std::string outputOptionsHelp() {
  return "  --out FILE.exr|FILE.png  the picture: linear float EXR, or tone-mapped PNG (default out.png)\n"
         "  --out-mask MASK.png    also write the mask of pixels where a reflector is visible\n"
         "  --exposure EV          PNG: exposure in stops before tone mapping, -64..64 (default 0)\n"
         "  --tonemap aces|clamp   PNG: the tone curve (default aces), then sRGB\n";
}

OutputOptions outputOptionsFromArguments(const Arguments& args) {
  OutputOptions options;
  options.imagePath = args.text("--out").value_or("out.png");
  std::vector<PathOption> outputs = {{"--out", options.imagePath}};
  requireExtension(outputs.back(), {".exr", ".png"});
  options.maskPath = args.text("--out-mask");
  if (options.maskPath) {
    outputs.push_back({"--out-mask", *options.maskPath});
    requireExtension(outputs.back(), {".png"});
  }
  checkOutputPaths(outputs);
  options.toneMap.exposureEV = args.number("--exposure", -64.0f, 64.0f).value_or(0.0f);
  if (auto curve = args.choice("--tonemap", {"aces", "clamp"})) options.toneMap.curve = image::parseToneCurve(*curve);
  return options;
}

void writeRenderOutput(const OutputOptions& options, const image::ImageRGBA& picture, const image::Mask& reflectorMask) {
  image::writeImage(options.imagePath, picture, options.toneMap);
  std::printf("wrote %s\n", options.imagePath.c_str());
  if (options.maskPath) {
    image::writeMaskPng(*options.maskPath, reflectorMask);
    std::printf("wrote %s\n", options.maskPath->c_str());
  }
}

}  // namespace spec::cli

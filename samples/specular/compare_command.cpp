// specular compare A.exr B.exr [--mask MASK.png] [--out-diff DIFF.png] [--json]
//                  [--threshold T] [--exposure EV] [--tonemap aces|clamp]
#include <cstdio>

#include "engine/image/compare.h"
#include "engine/image/exr_io.h"
#include "engine/image/png_io.h"
#include "samples/specular/arguments.h"
#include "samples/specular/commands.h"
#include "samples/specular/output_paths.h"

namespace spec::cli {
namespace {

const char* kCompareHelp =
    "usage: specular compare A.exr B.exr [options]\n"
    "\n"
    "Compares two linear EXR images of the same size after tone mapping both with the same\n"
    "settings, over all pixels or those of a mask, and prints the mean absolute error, RMSE,\n"
    "PSNR, the largest error and the share of pixels whose error exceeds a threshold.\n"
    "\n"
    "options:\n"
    "  --mask MASK.png       compare only where the mask is non-zero (e.g. render --out-mask)\n"
    "  --out-diff DIFF.png   write a false-colour difference image (8-bit, .png only)\n"
    "  --threshold T         per-pixel error threshold in [0,1] after tone mapping (default 2/255)\n"
    "  --exposure EV         exposure in stops applied before tone mapping (default 0)\n"
    "  --tonemap aces|clamp  tone curve (default aces)\n"
    "  --json                print the result as one JSON object\n";

}  // namespace

int runCompare(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"--mask", "--out-diff", "--threshold", "--exposure", "--tonemap"},
                       {"--json", "--help"});
  if (args.has("--help")) {
    std::fputs(kCompareHelp, stdout);
    return 0;
  }
  const std::vector<std::string> files = args.positional();
  if (files.size() != 2) throw UsageError("expected two images A.exr B.exr (see --help)");

  image::CompareOptions options;
  options.threshold = args.number("--threshold", 0.0f, 1.0f).value_or(options.threshold);
  options.toneMap.exposureEV = args.number("--exposure", -64.0f, 64.0f).value_or(0.0f);
  if (auto curve = args.choice("--tonemap", {"aces", "clamp"}))
    options.toneMap.curve = image::parseToneCurve(*curve);

  const auto diffPath = args.text("--out-diff");
  if (diffPath) {
    // The difference image is false colour for the eye, 8-bit: PNG only.
    requireExtension({"--out-diff", *diffPath}, {".png"});
    std::vector<PathOption> inputs = {{"A", files[0]}, {"B", files[1]}};
    if (auto maskPath = args.text("--mask")) inputs.push_back({"--mask", *maskPath});
    checkOutputPaths({{"--out-diff", *diffPath}}, inputs);
  }

  const image::ImageRGBA a = image::readExr(files[0]);
  const image::ImageRGBA b = image::readExr(files[1]);
  image::Mask mask;
  if (auto maskPath = args.text("--mask")) {
    mask = image::readMaskPng(*maskPath);
    options.mask = &mask;
  }
  const image::CompareResult result = image::compareImages(a, b, options);
  if (diffPath) image::writePng(*diffPath, image::makeDiffImage(a, b, options));
  const std::string report = args.has("--json") ? image::formatCompareJson(result)
                                                : image::formatCompareText(result);
  std::printf("%s\n", report.c_str());
  return 0;
}

}  // namespace spec::cli

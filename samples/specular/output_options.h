#pragma once
// The image outputs of `specular render`:
//   --out FILE.exr|FILE.png  --out-mask MASK.png  --exposure EV  --tonemap aces|clamp
#include <optional>
#include <string>
#include <vector>

#include "engine/image/image.h"
#include "engine/image/tonemap.h"
#include "samples/specular/arguments.h"

namespace spec::cli {

struct OutputOptions {
  std::string imagePath;                // .exr (linear) or .png (tone mapped)
  std::optional<std::string> maskPath;  // .png: where a reflector is visible
  image::ToneMapSettings toneMap;
};

std::vector<std::string> outputOptionNames();
std::string outputOptionsHelp();
// Checks the output paths (extensions, folders, what is there, no two the
// same: see output_paths.h) and the tone-map values before any rendering.
OutputOptions outputOptionsFromArguments(const Arguments& args);

// Writes the image (and, when asked for, the mask of reflector pixels), each
// atomically; prints what it wrote.
void writeRenderOutput(const OutputOptions& options, const image::ImageRGBA& picture, const image::Mask& reflectorMask);

}  // namespace spec::cli

#pragma once
// Comparing two renderings of the same view (raster against reference, a run
// against a golden image), and showing where they differ.
//
// What is measured, over the compared pixels (all, or those where the mask is
// non-zero) and the R, G, B channels (alpha is ignored):
// - Both images are tone mapped with the same settings to 8 bits (tonemap.h);
//   a channel's error is |a8 - b8| / 255, so errors lie on the 8-bit grid in
//   [0,1] and are exactly what one sees between the two PNGs.
// - A pixel's error is the largest of its three channel errors.
// - meanAbsError and rmse are over all compared channel errors (3 per pixel);
//   psnr = 20 log10(1 / rmse) dB, +infinity when rmse is 0.
// - maxError is the largest pixel error; shareOverThreshold is the fraction of
//   compared pixels whose error is greater than threshold (strictly).
// - linearMeanAbsError is the mean |a - b| of the linear RGB values (no
//   exposure, no curve), over the compared pixels that are finite in both.
// - A pixel where either image has a NaN or infinite RGB value counts as error
//   1 (so it is always over the threshold) and is counted in nonFinitePixels.
// With no compared pixels (an all-zero mask) every error is 0 and psnr is
// +infinity; check pixelCount.
#include <cstdint>
#include <string>

#include "engine/image/image.h"
#include "engine/image/tonemap.h"

namespace spec::image {

struct CompareOptions {
  float threshold = 2.0f / 255.0f;  // per-pixel error above which a pixel "differs"
  ToneMapSettings toneMap;          // applied to both images before comparing
  const Mask* mask = nullptr;       // when set, only pixels where it is non-zero
};

struct CompareResult {
  uint32_t width = 0;
  uint32_t height = 0;
  uint64_t pixelCount = 0;           // pixels compared
  double meanAbsError = 0.0;         // tone-mapped, in [0,1]
  double rmse = 0.0;                 // tone-mapped, in [0,1]
  double psnr = 0.0;                 // dB, +infinity when identical
  double maxError = 0.0;             // largest pixel error, in [0,1]
  uint32_t maxErrorX = 0;            // where it is (first such pixel in row order)
  uint32_t maxErrorY = 0;
  uint64_t pixelsOverThreshold = 0;  // pixels with error > threshold
  double shareOverThreshold = 0.0;   // pixelsOverThreshold / pixelCount (0 if none)
  double linearMeanAbsError = 0.0;   // linear radiance, finite pixels only
  uint64_t nonFinitePixels = 0;      // compared pixels with NaN/inf in either image
  float threshold = 0.0f;            // the threshold used
};

// Throws spec::Error when the sizes differ, an image's pixel count does not
// match its size, or the mask's size differs from the images'.
CompareResult compareImages(const ImageRGBA& a, const ImageRGBA& b,
                            const CompareOptions& options = {});

// A false-colour picture of the pixel errors: a viridis-like ramp (dark blue
// = 0, green-teal = threshold, yellow >= 2 x threshold); masked-out pixels grey
// (128); non-finite pixels magenta. Write it with writePng(path, ImageRGBA8).
ImageRGBA8 makeDiffImage(const ImageRGBA& a, const ImageRGBA& b,
                         const CompareOptions& options = {});

// One line: "pixels 4096, MAE 0.000123, RMSE ..., PSNR 48.1 dB, max 0.0118 at
// (3, 7), over 2/255: 0.0244% (1 px), linear MAE ..., non-finite 0".
std::string formatCompareText(const CompareResult& result);
// One JSON object with every field of CompareResult under the same names
// (psnr is null when infinite), no trailing newline.
std::string formatCompareJson(const CompareResult& result);

}  // namespace spec::image

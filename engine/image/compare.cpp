#include "engine/image/compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"

namespace spec::image {
namespace {

constexpr int kNonFinite = -1;

std::string sizeText(uint32_t width, uint32_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void checkInputs(const ImageRGBA& a, const ImageRGBA& b, const CompareOptions& options) {
  for (const ImageRGBA* image : {&a, &b})
    if (image->pixels.size() != size_t(image->width) * image->height)
      fail("compare", "image of " + sizeText(image->width, image->height) + " holds " +
                          std::to_string(image->pixels.size()) + " pixels");
  if (a.width != b.width || a.height != b.height)
    fail("compare", "images differ in size (" + sizeText(a.width, a.height) + " and " +
                        sizeText(b.width, b.height) + ")");
  if (const Mask* mask = options.mask) {
    if (mask->width != a.width || mask->height != a.height)
      fail("compare", "mask of " + sizeText(mask->width, mask->height) + " for images of " +
                          sizeText(a.width, a.height));
    if (mask->values.size() != size_t(mask->width) * mask->height)
      fail("compare", "mask of " + sizeText(mask->width, mask->height) + " holds " +
                          std::to_string(mask->values.size()) + " values");
  }
  if (!(options.threshold >= 0.0f && options.threshold <= 1.0f))
    fail("compare", "threshold " + std::to_string(options.threshold) + " is not in [0, 1]");
}

bool isFiniteRgb(glm::vec4 p) {
  return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b);
}

// Pixel i of both images, tone mapped: the largest channel difference in 8-bit
// levels, or kNonFinite. Also returns each channel's levels through `levels`.
int pixelErrorLevels(const ImageRGBA& a, const ImageRGBA& b, const ImageRGBA8& mappedA,
                     const ImageRGBA8& mappedB, size_t i, std::array<int, 3>& levels) {
  if (!isFiniteRgb(a.pixels[i]) || !isFiniteRgb(b.pixels[i])) return kNonFinite;
  int largest = 0;
  for (int c = 0; c < 3; ++c) {
    levels[c] = std::abs(int(mappedA.pixels[i][c]) - int(mappedB.pixels[i][c]));
    largest = std::max(largest, levels[c]);
  }
  return largest;
}

bool isCompared(const CompareOptions& options, size_t i) {
  return !options.mask || options.mask->values[i] != 0;
}

// A viridis-like ramp, sRGB, sampled at t = 0, 1/8, ..., 1.
glm::u8vec4 ramp(float t) {
  static constexpr std::array<std::array<float, 3>, 9> kStops = {{{68, 1, 84},
                                                                   {71, 44, 122},
                                                                   {59, 82, 139},
                                                                   {44, 114, 142},
                                                                   {33, 145, 140},
                                                                   {40, 174, 128},
                                                                   {94, 201, 98},
                                                                   {173, 220, 48},
                                                                   {253, 231, 37}}};
  const float scaled = std::clamp(t, 0.0f, 1.0f) * float(kStops.size() - 1);
  const size_t lower = std::min(size_t(scaled), kStops.size() - 2);
  const float f = scaled - float(lower);
  glm::u8vec4 colour(0, 0, 0, 255);
  for (int c = 0; c < 3; ++c)
    colour[c] = uint8_t(std::lround(kStops[lower][c] * (1.0f - f) + kStops[lower + 1][c] * f));
  return colour;
}

}  // namespace

CompareResult compareImages(const ImageRGBA& a, const ImageRGBA& b,
                            const CompareOptions& options) {
  checkInputs(a, b, options);
  const ImageRGBA8 mappedA = toneMap(a, options.toneMap);
  const ImageRGBA8 mappedB = toneMap(b, options.toneMap);

  CompareResult result;
  result.width = a.width;
  result.height = a.height;
  result.threshold = options.threshold;
  // Sums of 8-bit levels are integers, so the tone-mapped metrics are exact.
  uint64_t sumLevels = 0, sumSquaredLevels = 0, finitePixels = 0;
  double sumLinear = 0.0;
  int maxLevels = -1;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (!isCompared(options, i)) continue;
    ++result.pixelCount;
    std::array<int, 3> levels{};
    int pixelLevels = pixelErrorLevels(a, b, mappedA, mappedB, i, levels);
    if (pixelLevels == kNonFinite) {
      ++result.nonFinitePixels;
      pixelLevels = 255;
      levels = {255, 255, 255};
    } else {
      ++finitePixels;
      for (int c = 0; c < 3; ++c) sumLinear += std::abs(double(a.pixels[i][c]) - b.pixels[i][c]);
    }
    for (int level : levels) {
      sumLevels += uint64_t(level);
      sumSquaredLevels += uint64_t(level * level);
    }
    if (float(pixelLevels) / 255.0f > options.threshold) ++result.pixelsOverThreshold;
    if (pixelLevels > maxLevels) {
      maxLevels = pixelLevels;
      result.maxErrorX = uint32_t(i % a.width);
      result.maxErrorY = uint32_t(i / a.width);
    }
  }

  result.psnr = std::numeric_limits<double>::infinity();
  if (result.pixelCount == 0) return result;
  const double channels = 3.0 * double(result.pixelCount);
  result.meanAbsError = double(sumLevels) / (255.0 * channels);
  result.rmse = std::sqrt(double(sumSquaredLevels) / channels) / 255.0;
  if (result.rmse > 0.0) result.psnr = -20.0 * std::log10(result.rmse);
  result.maxError = double(maxLevels) / 255.0;
  result.shareOverThreshold = double(result.pixelsOverThreshold) / double(result.pixelCount);
  if (finitePixels > 0) result.linearMeanAbsError = sumLinear / (3.0 * double(finitePixels));
  return result;
}

ImageRGBA8 makeDiffImage(const ImageRGBA& a, const ImageRGBA& b, const CompareOptions& options) {
  checkInputs(a, b, options);
  const ImageRGBA8 mappedA = toneMap(a, options.toneMap);
  const ImageRGBA8 mappedB = toneMap(b, options.toneMap);
  // The threshold sits mid-ramp; errors of twice the threshold or more saturate.
  const float fullScale = 2.0f * options.threshold;

  ImageRGBA8 diff(a.width, a.height);
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    if (!isCompared(options, i)) {
      diff.pixels[i] = glm::u8vec4(128, 128, 128, 255);
      continue;
    }
    std::array<int, 3> levels{};
    const int pixelLevels = pixelErrorLevels(a, b, mappedA, mappedB, i, levels);
    if (pixelLevels == kNonFinite) {
      diff.pixels[i] = glm::u8vec4(255, 0, 255, 255);
      continue;
    }
    const float error = float(pixelLevels) / 255.0f;
    const float t = fullScale > 0.0f ? error / fullScale : (error > 0.0f ? 1.0f : 0.0f);
    diff.pixels[i] = ramp(t);
  }
  return diff;
}

std::string formatCompareText(const CompareResult& r) {
  char psnr[32];
  if (std::isinf(r.psnr))
    std::snprintf(psnr, sizeof psnr, "inf");
  else
    std::snprintf(psnr, sizeof psnr, "%.2f dB", r.psnr);
  char text[512];
  std::snprintf(text, sizeof text,
                "pixels %llu, MAE %.6g, RMSE %.6g, PSNR %s, max %.6g at (%u, %u), "
                "over %.3g/255: %.4g%% (%llu px), linear MAE %.6g, non-finite %llu",
                static_cast<unsigned long long>(r.pixelCount), r.meanAbsError, r.rmse, psnr,
                r.maxError, r.maxErrorX, r.maxErrorY, double(r.threshold) * 255.0,
                100.0 * r.shareOverThreshold,
                static_cast<unsigned long long>(r.pixelsOverThreshold), r.linearMeanAbsError,
                static_cast<unsigned long long>(r.nonFinitePixels));
  return text;
}

std::string formatCompareJson(const CompareResult& r) {
  nlohmann::ordered_json json;
  json["width"] = r.width;
  json["height"] = r.height;
  json["pixelCount"] = r.pixelCount;
  json["meanAbsError"] = r.meanAbsError;
  json["rmse"] = r.rmse;
  json["psnr"] = std::isinf(r.psnr) ? nlohmann::ordered_json(nullptr)
                                    : nlohmann::ordered_json(r.psnr);
  json["maxError"] = r.maxError;
  json["maxErrorX"] = r.maxErrorX;
  json["maxErrorY"] = r.maxErrorY;
  json["pixelsOverThreshold"] = r.pixelsOverThreshold;
  json["shareOverThreshold"] = r.shareOverThreshold;
  json["linearMeanAbsError"] = r.linearMeanAbsError;
  json["nonFinitePixels"] = r.nonFinitePixels;
  json["threshold"] = r.threshold;
  return json.dump();
}

}  // namespace spec::image

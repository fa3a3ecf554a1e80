#include "engine/image/tonemap.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace spec::image {
namespace {

// Clamps to [0,1]; NaN goes to 0 (std::clamp would pass it through).
float saturate(float x) {
  if (!(x > 0.0f)) return 0.0f;
  return x < 1.0f ? x : 1.0f;
}

float acesNarkowicz(float x) {
  // The fit reaches 1 at x ~= 7.25; limiting x keeps x*x finite for huge
  // inputs (and +inf) without changing any result.
  x = std::min(x, 16.0f);
  return saturate(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f));
}

uint8_t quantize(float unit) { return uint8_t(std::floor(unit * 255.0f + 0.5f)); }

// The exposure multiplier is computed once per image, not once per channel.
glm::u8vec4 toneMapExposedPixel(glm::vec4 p, float multiplier, ToneCurve curve) {
  glm::u8vec4 out;
  for (int c = 0; c < 3; ++c)
    out[c] = quantize(linearToSrgb(applyToneCurve(p[c] * multiplier, curve)));
  out.a = quantize(saturate(p.a));
  return out;
}

}  // namespace

ToneCurve parseToneCurve(std::string_view name) {
  if (name == "aces") return ToneCurve::Aces;
  if (name == "clamp") return ToneCurve::Clamp;
  fail("tone curve '" + std::string(name) + "'", "unknown (use 'aces' or 'clamp')");
}

const char* toneCurveName(ToneCurve curve) {
  switch (curve) {
    case ToneCurve::Aces: return "aces";
    case ToneCurve::Clamp: return "clamp";
  }
  return "unknown";
}

float linearToSrgb(float linear) {
  const float x = saturate(linear);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
  const float s = saturate(encoded);
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

glm::vec4 srgbToLinear(glm::vec4 c) {
  return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a};
}

glm::vec4 linearToSrgb(glm::vec4 c) {
  return {linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b), c.a};
}

float applyToneCurve(float x, ToneCurve curve) {
  if (!(x > 0.0f)) return 0.0f;  // negative and NaN
  switch (curve) {
    case ToneCurve::Aces: return acesNarkowicz(x);
    case ToneCurve::Clamp: return saturate(x);
  }
  return saturate(x);
}

float toneMapChannel(float linear, const ToneMapSettings& settings) {
  const float exposed = linear * std::exp2(settings.exposureEV);
  return linearToSrgb(applyToneCurve(exposed, settings.curve));
}

uint8_t toneMapChannel8(float linear, const ToneMapSettings& settings) {
  return quantize(toneMapChannel(linear, settings));
}

glm::u8vec4 toneMapPixel(glm::vec4 linearRgba, const ToneMapSettings& settings) {
  return toneMapExposedPixel(linearRgba, std::exp2(settings.exposureEV), settings.curve);
}

ImageRGBA8 toneMap(const ImageRGBA& image, const ToneMapSettings& settings) {
  // 2^64 is far beyond any useful exposure; NaN would silently blacken everything.
  if (!(std::abs(settings.exposureEV) <= 64.0f))
    fail("tone map", "exposure " + std::to_string(settings.exposureEV) +
                         " EV is not a number in [-64, 64]");
  if (image.pixels.size() != size_t(image.width) * image.height)
    fail("tone map", "image of " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " holds " +
                         std::to_string(image.pixels.size()) + " pixels");
  const float multiplier = std::exp2(settings.exposureEV);
  ImageRGBA8 out(image.width, image.height);
  std::transform(image.pixels.begin(), image.pixels.end(), out.pixels.begin(),
                 [&](glm::vec4 p) { return toneMapExposedPixel(p, multiplier, settings.curve); });
  return out;
}

}  // namespace spec::image

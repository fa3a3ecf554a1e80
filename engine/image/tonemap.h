#pragma once
// From linear radiance to 8-bit display values, and the sRGB transfer
// functions (shared by everything that encodes or decodes sRGB).
//
// For each colour channel c (alpha is only clamped to [0,1], never tone mapped):
//   x       = c * 2^exposureEV                        (exposure in stops)
//   t       = curve(x)                                 (in [0,1])
//     Aces:  curve(x) = clamp(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), 0, 1)
//            (Narkowicz 2015, "ACES Filmic Tone Mapping Curve"; saturates to 1
//             for x >= about 7.25)
//     Clamp: curve(x) = clamp(x, 0, 1)
//   d       = linearToSrgb(t)                          (sRGB OETF, IEC 61966-2-1)
//   8-bit   = round(d * 255)                           (round half up, 0..255)
// NaN and negative values map to 0, +infinity to 1 (255). toneMap() rejects an
// exposure that is NaN or outside [-64, 64] EV.
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "engine/image/image.h"

namespace spec::image {

enum class ToneCurve {
  Aces,   // the ACES filmic fit of Narkowicz 2015 (default)
  Clamp,  // no curve: clamp to [0,1]
};

struct ToneMapSettings {
  float exposureEV = 0.0f;  // multiplier 2^exposureEV applied before the curve
  ToneCurve curve = ToneCurve::Aces;
};

// "aces" or "clamp" (for command lines); anything else throws
// spec::Error("tone curve '<name>': ...").
ToneCurve parseToneCurve(std::string_view name);
const char* toneCurveName(ToneCurve curve);

// sRGB transfer functions on [0,1] (inputs outside are clamped; NaN gives 0):
//   linearToSrgb(x) = 12.92 x                  for x <= 0.0031308
//                     1.055 x^(1/2.4) - 0.055  otherwise
//   srgbToLinear(s) = s / 12.92                for s <= 0.04045
//                     ((s + 0.055) / 1.055)^2.4 otherwise
float linearToSrgb(float linear);
float srgbToLinear(float encoded);
// Colour channels converted, alpha passed through.
glm::vec4 srgbToLinear(glm::vec4 encodedRgba);
glm::vec4 linearToSrgb(glm::vec4 linearRgba);

// The curve alone (after exposure), result in [0,1].
float applyToneCurve(float x, ToneCurve curve);
// One colour channel: exposure, curve, OETF; result in [0,1] before quantizing.
float toneMapChannel(float linear, const ToneMapSettings& settings);
// One colour channel to 8 bits: round(toneMapChannel * 255).
uint8_t toneMapChannel8(float linear, const ToneMapSettings& settings);
// One pixel: RGB tone mapped, alpha = round(clamp(a, 0, 1) * 255).
glm::u8vec4 toneMapPixel(glm::vec4 linearRgba, const ToneMapSettings& settings);
// The whole image.
ImageRGBA8 toneMap(const ImageRGBA& image, const ToneMapSettings& settings);

}  // namespace spec::image

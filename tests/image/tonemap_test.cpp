#include "engine/image/tonemap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace spec::image {
namespace {

constexpr ToneMapSettings kClamp{0.0f, ToneCurve::Clamp};
constexpr ToneMapSettings kAces{0.0f, ToneCurve::Aces};
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(ToneMap, ZeroIsBlackAndHugeIsWhite) {
  for (const ToneMapSettings& settings : {kClamp, kAces}) {
    EXPECT_EQ(toneMapChannel8(0.0f, settings), 0);
    EXPECT_EQ(toneMapChannel8(1e30f, settings), 255);
    EXPECT_EQ(toneMapChannel8(kInf, settings), 255);
    EXPECT_EQ(toneMapChannel8(std::numeric_limits<float>::max(), settings), 255);
  }
}

TEST(ToneMap, NegativeAndNaNAreBlack) {
  for (const ToneMapSettings& settings : {kClamp, kAces}) {
    EXPECT_EQ(toneMapChannel8(-1.0f, settings), 0);
    EXPECT_EQ(toneMapChannel8(-kInf, settings), 0);
    EXPECT_EQ(toneMapChannel8(kNaN, settings), 0);
  }
}

TEST(ToneMap, SrgbKneeIsContinuous) {
  // Below the knee the OETF is linear with slope 12.92; both pieces meet there.
  EXPECT_NEAR(linearToSrgb(0.0031308f), 0.0404500f, 1e-6f);
  EXPECT_NEAR(linearToSrgb(0.0031309f), 0.0404500f, 1e-5f);
  EXPECT_FLOAT_EQ(linearToSrgb(0.001f), 0.01292f);
  EXPECT_NEAR(srgbToLinear(0.04045f), 0.0031308f, 1e-7f);
  EXPECT_FLOAT_EQ(srgbToLinear(0.02f), 0.02f / 12.92f);
  EXPECT_EQ(toneMapChannel8(0.0031308f, kClamp), 10);  // 10.31 rounds down
}

TEST(ToneMap, SrgbKnownValues) {
  EXPECT_FLOAT_EQ(linearToSrgb(1.0f), 1.0f);
  EXPECT_NEAR(linearToSrgb(0.5f), 0.735357f, 1e-6f);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-6f);
  EXPECT_EQ(toneMapChannel8(0.5f, kClamp), 188);  // 187.516
}

TEST(ToneMap, EverySrgbCodeSurvivesDecodeAndEncode) {
  for (int code = 0; code < 256; ++code)
    EXPECT_EQ(toneMapChannel8(srgbToLinear(float(code) / 255.0f), kClamp), code) << code;
}

TEST(ToneMap, AcesKnownValues) {
  // x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) at x = 1 is 2.54 / 3.16.
  EXPECT_FLOAT_EQ(applyToneCurve(1.0f, ToneCurve::Aces), 2.54f / 3.16f);
  EXPECT_EQ(toneMapChannel8(1.0f, kAces), 232);   // sRGB 0.90823 * 255 = 231.6
  EXPECT_EQ(toneMapChannel8(0.18f, kAces), 141);  // curve 0.26690, sRGB 0.55346
  EXPECT_FLOAT_EQ(applyToneCurve(7.3f, ToneCurve::Aces), 1.0f);
  EXPECT_LT(applyToneCurve(7.2f, ToneCurve::Aces), 1.0f);
}

TEST(ToneMap, ExposureIsInStops) {
  const ToneMapSettings plusOne{1.0f, ToneCurve::Clamp};
  const ToneMapSettings minusTwo{-2.0f, ToneCurve::Clamp};
  EXPECT_EQ(toneMapChannel8(0.25f, plusOne), toneMapChannel8(0.5f, kClamp));
  EXPECT_EQ(toneMapChannel8(2.0f, minusTwo), toneMapChannel8(0.5f, kClamp));
}

TEST(ToneMap, AlphaIsClampedNotToneMapped) {
  const glm::u8vec4 p = toneMapPixel({0.5f, 0.0f, 1.0f, 0.5f}, kAces);
  EXPECT_EQ(p.a, 128);  // 127.5 rounds half up
  EXPECT_EQ(toneMapPixel({0, 0, 0, 2.0f}, kAces).a, 255);
  EXPECT_EQ(toneMapPixel({0, 0, 0, -1.0f}, kAces).a, 0);
  EXPECT_EQ(p.r, toneMapChannel8(0.5f, kAces));
  EXPECT_EQ(p.b, toneMapChannel8(1.0f, kAces));
}

TEST(ToneMap, ImageAndBadExposure) {
  ImageRGBA image(2, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  image.at(1, 0) = glm::vec4(0.0f);
  const ImageRGBA8 mapped = toneMap(image, kClamp);
  ASSERT_EQ(mapped.pixels.size(), 2u);
  EXPECT_EQ(mapped.at(0, 0), glm::u8vec4(188, 188, 188, 255));
  EXPECT_EQ(mapped.at(1, 0), glm::u8vec4(0, 0, 0, 0));
  EXPECT_THROW(toneMap(image, ToneMapSettings{kNaN, ToneCurve::Aces}), Error);
  EXPECT_THROW(toneMap(image, ToneMapSettings{100.0f, ToneCurve::Aces}), Error);
}

TEST(ToneMap, CurveNames) {
  EXPECT_EQ(parseToneCurve("aces"), ToneCurve::Aces);
  EXPECT_EQ(parseToneCurve("clamp"), ToneCurve::Clamp);
  EXPECT_STREQ(toneCurveName(ToneCurve::Clamp), "clamp");
  try {
    parseToneCurve("reinhard");
    FAIL() << "expected spec::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "tone curve 'reinhard': unknown (use 'aces' or 'clamp')");
  }
}

}  // namespace
}  // namespace spec::image

#include "engine/image/compare.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "tests/image/error_matchers.h"

namespace spec::image {
namespace {

using test::expectErrorNaming;

// With the clamp curve and no exposure, srgbToLinear(code / 255) tone maps to
// exactly `code` (see ToneMap.EverySrgbCodeSurvivesDecodeAndEncode), so tests
// can set 8-bit errors precisely.
constexpr ToneMapSettings kClamp{0.0f, ToneCurve::Clamp};
float linearOfCode(int code) { return srgbToLinear(float(code) / 255.0f); }
glm::vec4 grey(int code) {
  const float v = linearOfCode(code);
  return {v, v, v, 1.0f};
}

CompareOptions clampOptions(const Mask* mask = nullptr) {
  CompareOptions options;
  options.toneMap = kClamp;
  options.mask = mask;
  return options;
}

TEST(Compare, IdenticalImagesHaveNoErrorAndInfinitePsnr) {
  const ImageRGBA image(64, 64, grey(100));
  const CompareResult r = compareImages(image, image, clampOptions());
  EXPECT_EQ(r.pixelCount, 64u * 64u);
  EXPECT_EQ(r.meanAbsError, 0.0);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_EQ(r.pixelsOverThreshold, 0u);
  EXPECT_EQ(r.shareOverThreshold, 0.0);
  EXPECT_EQ(r.linearMeanAbsError, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr) && r.psnr > 0);

  const nlohmann::json json = nlohmann::json::parse(formatCompareJson(r));
  EXPECT_TRUE(json["psnr"].is_null());
  EXPECT_EQ(json["pixelCount"], 4096);
  EXPECT_NE(formatCompareText(r).find("PSNR inf"), std::string::npos);
}

TEST(Compare, OneChangedPixelGivesExactMetrics) {
  const ImageRGBA a(64, 64, grey(188));
  ImageRGBA b = a;
  b.at(5, 9).r = linearOfCode(255);  // 67 levels in one channel of one pixel
  const CompareResult r = compareImages(a, b, clampOptions());
  const double channels = 3.0 * 4096.0;
  EXPECT_EQ(r.pixelCount, 4096u);
  EXPECT_DOUBLE_EQ(r.meanAbsError, 67.0 / (255.0 * channels));
  EXPECT_DOUBLE_EQ(r.rmse, std::sqrt(67.0 * 67.0 / channels) / 255.0);
  EXPECT_DOUBLE_EQ(r.psnr, -20.0 * std::log10(r.rmse));
  EXPECT_DOUBLE_EQ(r.maxError, 67.0 / 255.0);
  EXPECT_EQ(r.maxErrorX, 5u);
  EXPECT_EQ(r.maxErrorY, 9u);
  EXPECT_EQ(r.pixelsOverThreshold, 1u);
  EXPECT_DOUBLE_EQ(r.shareOverThreshold, 1.0 / 4096.0);
  EXPECT_DOUBLE_EQ(r.linearMeanAbsError, (1.0 - double(linearOfCode(188))) / channels);

  const nlohmann::json json = nlohmann::json::parse(formatCompareJson(r));
  EXPECT_DOUBLE_EQ(json["shareOverThreshold"].get<double>(), 1.0 / 4096.0);
  EXPECT_EQ(json["maxErrorX"], 5);
  EXPECT_DOUBLE_EQ(json["psnr"].get<double>(), r.psnr);
}

TEST(Compare, ThresholdIsStrict) {
  const ImageRGBA a(8, 8, grey(100));
  ImageRGBA b = a;
  b.at(0, 0) = grey(102);  // 2 levels: at the default threshold, not over it
  b.at(1, 0) = grey(97);   // 3 levels: over
  const CompareResult r = compareImages(a, b, clampOptions());
  EXPECT_EQ(r.pixelsOverThreshold, 1u);
  EXPECT_DOUBLE_EQ(r.maxError, 3.0 / 255.0);
  EXPECT_EQ(r.maxErrorX, 1u);
}

TEST(Compare, MaskedComparisonCountsOnlyMaskedPixels) {
  const ImageRGBA a(16, 16, grey(50));
  ImageRGBA b = a;
  b.at(2, 2) = grey(60);    // outside the mask
  b.at(10, 3) = grey(150);  // inside
  Mask mask{16, 16, std::vector<uint8_t>(256, 0)};
  for (uint32_t x = 8; x < 12; ++x) mask.at(x, 3) = 1;  // 4 pixels
  mask.at(0, 15) = 255;                                   // non-zero counts as in

  const CompareResult r = compareImages(a, b, clampOptions(&mask));
  EXPECT_EQ(r.pixelCount, 5u);
  EXPECT_EQ(r.pixelsOverThreshold, 1u);
  EXPECT_DOUBLE_EQ(r.shareOverThreshold, 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(r.meanAbsError, 3.0 * 100.0 / (255.0 * 15.0));
  EXPECT_EQ(r.maxErrorX, 10u);

  const Mask none{16, 16, std::vector<uint8_t>(256, 0)};
  const CompareResult empty = compareImages(a, b, clampOptions(&none));
  EXPECT_EQ(empty.pixelCount, 0u);
  EXPECT_EQ(empty.meanAbsError, 0.0);
  EXPECT_TRUE(std::isinf(empty.psnr));
}

TEST(Compare, NonFinitePixelsCountAsFullError) {
  const ImageRGBA a(4, 4, grey(10));
  ImageRGBA b = a;
  b.at(3, 3).g = std::numeric_limits<float>::quiet_NaN();
  const CompareResult r = compareImages(a, b, clampOptions());
  EXPECT_EQ(r.nonFinitePixels, 1u);
  EXPECT_EQ(r.maxError, 1.0);
  EXPECT_EQ(r.pixelsOverThreshold, 1u);
  EXPECT_DOUBLE_EQ(r.meanAbsError, 3.0 / 48.0);
  EXPECT_EQ(r.linearMeanAbsError, 0.0);  // over the 15 finite pixels only
}

TEST(Compare, AcesDefaultComparesToneMappedValues) {
  const ImageRGBA a(4, 4, glm::vec4(100.0f));
  const ImageRGBA b(4, 4, glm::vec4(200.0f));  // both saturate to 255 under ACES
  const CompareResult r = compareImages(a, b);
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_DOUBLE_EQ(r.linearMeanAbsError, 100.0);
}

TEST(Compare, BadInputsAreClearErrors) {
  const ImageRGBA a(4, 4), b(4, 5);
  expectErrorNaming("compare", "images differ in size (4x4 and 4x5)",
                    [&] { compareImages(a, b); });
  const Mask small{2, 2, std::vector<uint8_t>(4, 1)};
  expectErrorNaming("compare", "mask of 2x2 for images of 4x4",
                    [&] { compareImages(a, a, clampOptions(&small)); });
  CompareOptions nanThreshold;
  nanThreshold.threshold = std::numeric_limits<float>::quiet_NaN();
  expectErrorNaming("compare", "threshold", [&] { compareImages(a, a, nanThreshold); });
  expectErrorNaming("compare", "images differ in size", [&] { makeDiffImage(a, b); });
}

TEST(Compare, DiffImageColours) {
  const ImageRGBA a(4, 1, grey(100));
  ImageRGBA b = a;
  b.at(1, 0) = grey(102);  // the threshold: mid-ramp
  b.at(2, 0) = grey(200);  // far over: end of the ramp
  b.at(3, 0).b = std::numeric_limits<float>::infinity();
  const ImageRGBA8 diff = makeDiffImage(a, b, clampOptions());
  ASSERT_EQ(diff.pixels.size(), 4u);
  EXPECT_EQ(diff.at(0, 0), glm::u8vec4(68, 1, 84, 255));
  EXPECT_EQ(diff.at(1, 0), glm::u8vec4(33, 145, 140, 255));
  EXPECT_EQ(diff.at(2, 0), glm::u8vec4(253, 231, 37, 255));
  EXPECT_EQ(diff.at(3, 0), glm::u8vec4(255, 0, 255, 255));

  Mask mask{4, 1, {0, 1, 1, 1}};
  EXPECT_EQ(makeDiffImage(a, b, clampOptions(&mask)).at(0, 0), glm::u8vec4(128, 128, 128, 255));
}

}  // namespace
}  // namespace spec::image

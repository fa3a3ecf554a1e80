#include "pixel_checks.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spec::reference::test {

void PixelChecks::expectNear(uint32_t x, uint32_t y, const glm::vec3& actual, const glm::dvec3& want,
                             double relative, double absolute) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(double(actual[c]) - want[c]) <= relative * std::abs(want[c]) + absolute) continue;
    if (++mismatches_ <= kReported) {
      ADD_FAILURE() << "pixel " << x << "," << y << " channel " << c << ": " << actual[c]
                    << ", expected " << want[c];
    }
    return;
  }
}

void PixelChecks::expectTrue(bool ok, uint32_t x, uint32_t y, const std::string& what) {
  if (ok) return;
  if (++mismatches_ <= kReported) ADD_FAILURE() << "pixel " << x << "," << y << ": " << what;
}

}  // namespace spec::reference::test

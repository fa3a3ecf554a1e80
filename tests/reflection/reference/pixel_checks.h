#pragma once
// Per-pixel expectations that report the first few mismatches in full and
// then only count, so a broken image fails with a short, readable log.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace spec::reference::test {

class PixelChecks {
 public:
  // |actual - want| <= relative * |want| + absolute in every channel.
  void expectNear(uint32_t x, uint32_t y, const glm::vec3& actual, const glm::dvec3& want, double relative,
                  double absolute);
  void expectTrue(bool ok, uint32_t x, uint32_t y, const std::string& what);

  int mismatches() const { return mismatches_; }

 private:
  static constexpr int kReported = 5;
  int mismatches_ = 0;
};

}  // namespace spec::reference::test

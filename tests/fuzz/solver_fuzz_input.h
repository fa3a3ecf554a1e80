#pragma once
// The solver fuzzer's input, shared with the seed generator: this header, then
// vertices (three floats each) to the end of the input. Read with memcpy, so
// every bit pattern of every float (NaN, infinities, denormals, huge values)
// reaches the solver's own checks.
#include <cstdint>

namespace spec::fuzz {

enum class FuzzReflector : uint8_t {
  Analytic = 0,         // the header's ellipsoid (the sphere fast path when round and centred)
  CubeMapEllipsoid = 1, // a fixed cube map of an off-centre ellipsoid, 16^2 per face
  CubeMapRevolution = 2,// a fixed cube map of a surface of revolution, 16^2 per face
};
inline constexpr uint8_t kFuzzReflectorCount = 3;

struct SolverFuzzHeader {
  uint8_t solver;         // low bit: 0 robust, 1 rh06
  uint8_t reflector;      // FuzzReflector, modulo kFuzzReflectorCount
  uint8_t side;           // low bit: 0 outside (convex), 1 inside (concave)
  uint8_t reserved;
  uint32_t maxIterations; // as given: 1..1000 is valid
  float tolerancePx;      // (0, 100] is valid
  float center[3];        // the analytic ellipsoid
  float radii[3];
  float rotation[4];      // its axes, a quaternion (w, x, y, z), normalised by the harness
  float origin[3];        // O for the analytic reflector
  float clip[4];          // the clip plane's normal (normalised by the harness when not 0) and offset
  float eye[3];
  float pixelsPerRadian;
};
static_assert(sizeof(SolverFuzzHeader) == 96, "the seed generator writes this layout byte for byte");

}  // namespace spec::fuzz

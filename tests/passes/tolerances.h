#pragma once
// The bounds of the reflection image-diff tests, read from the one data file
// tests/passes/tolerances.json (its path compiled in; each value with a "why" saying where it came
// from). Missing entries fail the test that needs them.
#include <string>

namespace spec::passes_test {

struct SceneTolerance {
  double exactMeanAbsErrorMax = 0.0;  // tone-mapped MAE of exact vs reference, reflector pixels
  double envMapOverExactMin = 0.0;    // envmap MAE / exact MAE must reach this (0: not asserted)
  double minReflectorPixels = 0.0;    // the compared region must be at least this large
};

struct Tolerances {
  unsigned size = 0;         // image width = height
  unsigned envMapFaceSize = 0;
};

// Throws spec::Error naming the file and the entry when it is missing or malformed.
Tolerances loadTolerances();
SceneTolerance sceneTolerance(const std::string& scene);
// A bound of the tests that each need one pass (pass_guard_test.cpp), under
// "pass_guards" in the file.
double passGuardBound(const std::string& name);

}  // namespace spec::passes_test

#pragma once
// What a caller chooses about the per-vertex reflection solver, and the
// statuses it reports, as C++ enums over the constants in shared/solver_types.h.
#include <cstdint>
#include <string>

#include "shared/solver_types.h"

namespace spec::reflection {

enum class SolverKind : uint32_t {
  Robust = SPEC_SOLVER_ROBUST,  // damped Newton with line search: the default
  Rh06 = SPEC_SOLVER_RH06,      // the paper's triangle secant method
};

enum class SolverStatus : uint32_t {
  Converged = SPEC_SOLVER_CONVERGED,
  MaxIterations = SPEC_SOLVER_MAX_ITERATIONS,
  NoReflection = SPEC_SOLVER_NO_REFLECTION,
  Inside = SPEC_SOLVER_INSIDE,
  InvalidInput = SPEC_SOLVER_INVALID_INPUT,
  Unstable = SPEC_SOLVER_UNSTABLE,
};
inline constexpr uint32_t kSolverStatusCount = SPEC_SOLVER_STATUS_COUNT;

enum class SolverDevice { Gpu, Cpu };

struct SolverOptions {
  SolverKind kind = SolverKind::Robust;
  uint32_t maxIterations = 24;
  float tolerancePx = 0.25f;  // stop once an iteration moves the reflection less than this
  SolverDevice device = SolverDevice::Gpu;
};

// "robust", "rh06"; parseSolverKind throws spec::Error("--solver: ...") for other names.
const char* solverKindName(SolverKind kind);
SolverKind parseSolverKind(const std::string& name);

// "converged", "max_iterations", "no_reflection", "inside", "invalid_input", "unstable".
const char* solverStatusName(SolverStatus status);

// Throws spec::Error naming the option when a value is out of range
// (maxIterations 1..1000, tolerancePx finite and in (0, 100]).
void validateSolverOptions(const SolverOptions& options);

}  // namespace spec::reflection

#include "reflection/solver/solver_options.h"

#include <cmath>

#include "engine/base/error.h"

namespace spec::reflection {

const char* solverKindName(SolverKind kind) {
  return kind == SolverKind::Rh06 ? "rh06" : "robust";
}

SolverKind parseSolverKind(const std::string& name) {
  if (name == "robust") return SolverKind::Robust;
  if (name == "rh06") return SolverKind::Rh06;
  fail("--solver", "unknown solver '" + name + "' (expected robust or rh06)");
}

const char* solverStatusName(SolverStatus status) {
  switch (status) {
    case SolverStatus::Converged: return "converged";
    case SolverStatus::MaxIterations: return "max_iterations";
    case SolverStatus::NoReflection: return "no_reflection";
    case SolverStatus::Inside: return "inside";
    case SolverStatus::InvalidInput: return "invalid_input";
    case SolverStatus::Unstable: return "unstable";
  }
  return "unknown";
}

void validateSolverOptions(const SolverOptions& options) {
  if (options.maxIterations < 1 || options.maxIterations > 1000)
    fail("--max-iterations", std::to_string(options.maxIterations) + " is outside 1..1000");
  if (!std::isfinite(options.tolerancePx) || options.tolerancePx <= 0.0f || options.tolerancePx > 100.0f)
    fail("--tolerance", std::to_string(options.tolerancePx) + " px is outside (0, 100]");
}

}  // namespace spec::reflection

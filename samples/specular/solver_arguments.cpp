#include "samples/specular/solver_arguments.h"

#include <cstdio>

namespace spec::cli {

std::vector<std::string> solverValueOptionNames() { return {"--solver", "--max-iterations", "--tolerance"}; }

std::string solverOptionsHelp() {
  const reflection::SolverOptions defaults;
  char tolerance[32];
  std::snprintf(tolerance, sizeof(tolerance), "%g", defaults.tolerancePx);
  return std::string("  --solver robust|rh06   robust: damped Newton with line search (default);\n"
                     "                         rh06: the paper's triangle secant method\n"
                     "  --max-iterations N     iteration limit per vertex, 1..1000 (default ") +
         std::to_string(defaults.maxIterations) +
         ")\n"
         "  --tolerance PX         stop once a step moves the reflection less than PX pixels,\n"
         "                         (0, 100] (default " +
         tolerance +
         ")\n";
}

reflection::SolverOptions solverOptionsFromArguments(const Arguments& args) {
  reflection::SolverOptions options;
  if (auto solver = args.choice("--solver", {"robust", "rh06"})) options.kind = reflection::parseSolverKind(*solver);
  options.maxIterations = uint32_t(args.integer("--max-iterations", 1, 1000).value_or(options.maxIterations));
  if (auto tolerance = args.number("--tolerance", 0.0f, 100.0f)) {
    if (*tolerance <= 0.0f) throw UsageError("--tolerance " + *args.text("--tolerance") + ": must be positive");
    options.tolerancePx = *tolerance;
  }
  return options;
}

}  // namespace spec::cli

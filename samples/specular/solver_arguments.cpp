#include "samples/specular/solver_arguments.h"

namespace spec::cli {

std::vector<std::string> solverValueOptionNames() { return {"--solver", "--max-iterations", "--tolerance"}; }

std::string solverOptionsHelp() {
  return "  --solver robust|rh06   robust: damped Newton with line search (default);\n"
         "                         rh06: the paper's triangle secant method\n"
         "  --max-iterations N     iteration limit per vertex, 1..1000 (default 16)\n"
         "  --tolerance PX         stop once a step moves the reflection less than PX pixels,\n"
         "                         (0, 100] (default 0.25)\n"
         "  --cpu                  run the solver's C++ twin instead of the compute shader\n";
}

reflection::SolverOptions solverOptionsFromArguments(const Arguments& args) {
  reflection::SolverOptions options;
  if (auto solver = args.choice("--solver", {"robust", "rh06"})) options.kind = reflection::parseSolverKind(*solver);
  options.maxIterations = uint32_t(args.integer("--max-iterations", 1, 1000).value_or(options.maxIterations));
  if (auto tolerance = args.number("--tolerance", 0.0f, 100.0f)) {
    if (*tolerance <= 0.0f) throw UsageError("--tolerance " + *args.text("--tolerance") + ": must be positive");
    options.tolerancePx = *tolerance;
  }
  options.device = args.has("--cpu") ? reflection::SolverDevice::Cpu : reflection::SolverDevice::Gpu;
  return options;
}

}  // namespace spec::cli

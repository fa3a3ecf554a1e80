#pragma once
// The solver options shared by `render --method exact` and `solve`:
//   --solver robust|rh06  --max-iterations N  --tolerance PX
// (`solve --cpu`, the CPU twin, is solve's own: the renderer solves through
// the module's public API, on the GPU only.)
#include <string>
#include <vector>

#include "reflection/solver/solver_options.h"
#include "samples/specular/arguments.h"

namespace spec::cli {

std::vector<std::string> solverValueOptionNames();  // the options that take a value
std::string solverOptionsHelp();
reflection::SolverOptions solverOptionsFromArguments(const Arguments& args);

}  // namespace spec::cli

#pragma once
// The tool's commands; each parses its own options and returns the exit code.
#include <string>
#include <vector>

namespace spec::cli {

int runRender(const std::vector<std::string>& args);
int runSolve(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runDemo(const std::vector<std::string>& args);

}  // namespace spec::cli

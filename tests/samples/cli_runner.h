#pragma once
// Runs the `specular` binary with arguments and captures its exit code, stdout
// and stderr, for tests of the tool as a user sees it.
#include <string>
#include <vector>

namespace spec::testing {

struct CliRun {
  int exitCode = -1;
  std::string out;
  std::string err;
};

CliRun runCli(const std::vector<std::string>& args);

// A fresh, empty folder under $SPECULAR_TEST_OUTPUT (or the temp folder) for one test.
std::string freshTestFolder(const std::string& name);

}  // namespace spec::testing

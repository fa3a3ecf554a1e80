#pragma once
// Runs the `specular` binary with arguments and captures its exit code, stdout
// and stderr, for tests of the tool as a user sees it. The binary is started
// with posix_spawn (no shell between), so a test can also signal it.
#include <sys/types.h>

#include <string>
#include <vector>

namespace spec::testing {

struct CliRun {
  int exitCode = -1;  // 128 + N when killed by signal N, as a shell reports it
  std::string out;
  std::string err;
};

CliRun runCli(const std::vector<std::string>& args);

// A run of `specular` in the background. The destructor kills and reaps it if
// the test did not wait for it.
class CliProcess {
 public:
  explicit CliProcess(const std::vector<std::string>& args);
  ~CliProcess();
  CliProcess(const CliProcess&) = delete;
  CliProcess& operator=(const CliProcess&) = delete;

  bool running();
  void signal(int signal) const;
  CliRun wait();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string capture_;  // stdout and stderr go to capture_ + ".out" / ".err"
};

// A fresh, empty folder under $SPECULAR_TEST_OUTPUT (or the temp folder) for one test.
std::string freshTestFolder(const std::string& name);

}  // namespace spec::testing

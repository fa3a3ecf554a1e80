#include "tests/samples/cli_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spec::testing {
namespace {

std::string quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

std::string freshTestFolder(const std::string& name) {
  const char* root = std::getenv("SPECULAR_TEST_OUTPUT");
  std::filesystem::path folder =
      std::filesystem::path(root ? root : std::filesystem::temp_directory_path().string()) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder.string();
}

CliRun runCli(const std::vector<std::string>& args) {
  static int counter = 0;
  const std::filesystem::path capture =
      std::filesystem::temp_directory_path() / ("specular-cli-" + std::to_string(::getpid()) + "-" +
                                               std::to_string(counter++));
  std::string command = quote(SPECULAR_CLI_PATH);
  for (const std::string& arg : args) command += " " + quote(arg);
  command += " >" + quote(capture.string() + ".out") + " 2>" + quote(capture.string() + ".err") + " </dev/null";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = slurp(capture.string() + ".out");
  run.err = slurp(capture.string() + ".err");
  std::filesystem::remove(capture.string() + ".out");
  std::filesystem::remove(capture.string() + ".err");
  return run;
}

}  // namespace spec::testing

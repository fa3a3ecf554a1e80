#pragma once
// The checks every command makes on its output files before any work, so a
// bad output path fails in a second rather than after a render, and nothing
// is written when any output is bad.
#include <string>
#include <vector>

namespace spec::cli {

// A file named on the command line and the option (or role) that named it.
struct PathOption {
  std::string option;  // "--out", "--out-mask", "A", ...
  std::string path;
};

// The extension of `path`, lower case, with its dot ("" when none).
std::string lowerExtension(const std::string& path);

// Throws UsageError("<option> <path>: expected a <one of extensions> file name").
void requireExtension(const PathOption& output, const std::vector<std::string>& extensions);

// For each output, what image::checkPathOption checks (folder exists and is
// writable, the name is not too long, nothing but a regular file is there),
// and that no two outputs, and no output and input, name the same file.
// Throws UsageError naming the option; writes nothing.
void checkOutputPaths(const std::vector<PathOption>& outputs, const std::vector<PathOption>& inputs = {});

}  // namespace spec::cli

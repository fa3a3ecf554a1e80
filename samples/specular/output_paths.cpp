#include "samples/specular/output_paths.h"

#include <cctype>
#include <filesystem>
#include <optional>
#include <system_error>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "samples/specular/arguments.h"

namespace spec::cli {
namespace {

namespace fs = std::filesystem;

// The absolute path with ".", ".." and linked folders resolved, as far as it exists.
std::optional<fs::path> resolved(const std::string& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  if (ec) return std::nullopt;
  fs::path canonical = fs::weakly_canonical(absolute, ec);
  if (ec) return std::nullopt;
  return canonical;
}

// Same file: the same resolved path or, when both exist, the same inode (hard links).
bool sameFile(const std::string& a, const std::string& b) {
  const std::optional<fs::path> resolvedA = resolved(a), resolvedB = resolved(b);
  if (resolvedA && resolvedB && *resolvedA == *resolvedB) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

std::string lowerExtension(const std::string& path) {
  std::string extension = fs::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower((unsigned char)c));
  return extension;
}

void requireExtension(const PathOption& output, const std::vector<std::string>& extensions) {
  const std::string extension = lowerExtension(output.path);
  std::string list;
  for (const std::string& allowed : extensions) {
    if (extension == allowed) return;
    list += (list.empty() ? "" : " or ") + allowed;
  }
  throw UsageError(output.option + " " + output.path + ": expected a " + list + " file name");
}

void checkOutputPaths(const std::vector<PathOption>& outputs, const std::vector<PathOption>& inputs) {
  for (size_t i = 0; i < outputs.size(); ++i) {
    const PathOption& output = outputs[i];
    try {
      image::checkOutputPath(output.path);
    } catch (const Error& e) {
      throw UsageError(output.option + " " + e.what());
    }
    std::vector<PathOption> others(outputs.begin(), outputs.begin() + std::ptrdiff_t(i));
    others.insert(others.end(), inputs.begin(), inputs.end());
    for (const PathOption& other : others)
      if (sameFile(output.path, other.path))
        throw UsageError(output.option + " " + output.path + ": names the same file as " + other.option + " " +
                         other.path);
  }
}

}  // namespace spec::cli

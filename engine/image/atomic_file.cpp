#include "engine/image/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "engine/base/error.h"

namespace spec::image {
namespace {

namespace fs = std::filesystem;

// "<folder>/<stem>.tmp-<pid>-<n><ext>": unique per process and call, in the
// target's folder (so the rename never crosses file systems), and keeping the
// extension for writers that look at it.
fs::path temporaryPathFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++) + target.extension().string();
  return target.parent_path() / name;
}

void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

void checkFolderWritable(const std::string& path, const fs::path& folder) {
  const fs::path shown = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  const fs::file_status status = fs::status(shown, ec);
  if (!fs::exists(status)) fail(path, "folder '" + shown.string() + "' does not exist");
  if (!fs::is_directory(status)) fail(path, "'" + shown.string() + "' is not a folder");
  if (::access(shown.c_str(), W_OK) != 0)
    fail(path, "folder '" + shown.string() + "' is not writable");
}

}  // namespace

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write) {
  const fs::path target(path);
  if (target.filename().empty()) fail(path, "not a file name");
  checkFolderWritable(path, target.parent_path());
  if (fs::is_directory(target)) fail(path, "is a folder");

  const fs::path temporary = temporaryPathFor(target);
  try {
    write(temporary.string());
  } catch (...) {
    removeQuietly(temporary);
    throw;
  }
  if (!fs::is_regular_file(temporary)) {
    removeQuietly(temporary);
    fail(path, "the writer produced no file");
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    removeQuietly(temporary);
    fail(path, "cannot replace the file: " + ec.message());
  }
}

}  // namespace spec::image

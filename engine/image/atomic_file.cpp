#include "engine/image/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "engine/base/error.h"

namespace spec::image {
namespace {

namespace fs = std::filesystem;

// The registry of temporaries being written, read by removeTemporaryFiles()
// from a signal handler: fixed storage, lock-free states, no allocation.
enum SlotState : int { kFree, kFilling, kLive };
struct TemporarySlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX + 64];
};
static_assert(std::atomic<int>::is_always_lock_free, "signal handlers need lock-free atomics");
constexpr size_t kSlotCount = 32;
std::array<TemporarySlot, kSlotCount> temporarySlots;

// Holds a slot for one temporary while it is written; more concurrent writes
// than slots is an error rather than a temporary a signal could leave behind.
class TemporaryRegistration {
 public:
  TemporaryRegistration(const std::string& target, const std::string& temporary) {
    if (temporary.size() >= sizeof(TemporarySlot::path)) fail(target, "path is too long");
    for (TemporarySlot& slot : temporarySlots) {
      int expected = kFree;
      if (slot.state.compare_exchange_strong(expected, kFilling)) {
        std::memcpy(slot.path, temporary.c_str(), temporary.size() + 1);
        slot.state.store(kLive);
        slot_ = &slot;
        return;
      }
    }
    fail(target, "more than " + std::to_string(kSlotCount) + " files are being written at once");
  }
  ~TemporaryRegistration() { slot_->state.store(kFree); }
  TemporaryRegistration(const TemporaryRegistration&) = delete;
  TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

 private:
  TemporarySlot* slot_ = nullptr;
};

// "<folder>/.<name>.tmp-<pid>-<n>": unique per process and call, in the
// target's folder (so the rename never crosses file systems).
fs::path temporaryPathFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++);
  return target.parent_path() / name;
}

void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

void checkFolderWritable(const std::string& path, const fs::path& folder) {
  const std::string shown = folder.empty() ? std::string(".") : folder.string();
  struct stat status {};
  if (::stat(shown.c_str(), &status) != 0) {
    if (errno == ENOENT) fail(path, "folder '" + shown + "' does not exist");
    if (errno == ENOTDIR) fail(path, "'" + shown + "' is not a folder");
    fail(path, "folder '" + shown + "': " + std::strerror(errno));
  }
  if (!S_ISDIR(status.st_mode)) fail(path, "'" + shown + "' is not a folder");
  if (::access(shown.c_str(), W_OK | X_OK) != 0) fail(path, "folder '" + shown + "' is not writable");
}

// Fails unless `path` is free or holds a regular file (lstat: a link is not followed).
void checkReplaceable(const std::string& path) {
  struct stat status {};
  if (::lstat(path.c_str(), &status) != 0) {
    if (errno == ENOENT) return;
    fail(path, std::strerror(errno));
  }
  if (S_ISREG(status.st_mode)) return;
  if (S_ISDIR(status.st_mode)) fail(path, "is a folder");
  if (S_ISLNK(status.st_mode))
    fail(path, "is a symbolic link; outputs are not written through links, name the file it points to");
  fail(path, "is not a regular file (a device, FIFO or socket); outputs replace only regular files");
}

}  // namespace

void checkOutputPath(const std::string& path) {
  const fs::path target(path);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..") fail(path, "not a file name");
  if (name.size() > kMaxOutputNameLength)
    fail(path, "file name of " + std::to_string(name.size()) + " characters is too long (at most " +
                   std::to_string(kMaxOutputNameLength) + ")");
  if (path.size() >= PATH_MAX)
    fail(path, "path of " + std::to_string(path.size()) + " characters is too long (at most " +
                   std::to_string(PATH_MAX - 1) + ")");
  checkFolderWritable(path, target.parent_path());
  checkReplaceable(path);
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write) {
  checkOutputPath(path);
  const fs::path target(path);
  const fs::path temporary = temporaryPathFor(target);
  const TemporaryRegistration registration(path, temporary.string());
  try {
    write(temporary.string());
    std::error_code ec;
    if (!fs::is_regular_file(temporary, ec)) fail(path, "the writer produced no file");
    checkReplaceable(path);  // again: something may have appeared there meanwhile
    fs::rename(temporary, target, ec);
    if (ec) fail(path, "cannot replace the file: " + ec.message());
  } catch (...) {
    removeQuietly(temporary);
    throw;
  }
}

void removeTemporaryFiles() {
  for (TemporarySlot& slot : temporarySlots)
    if (slot.state.load() == kLive) ::unlink(slot.path);
}

}  // namespace spec::image

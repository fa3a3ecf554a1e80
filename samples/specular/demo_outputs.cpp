#include "samples/specular/demo_outputs.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <vector>

#include "engine/base/error.h"
#include "engine/image/atomic_file.h"
#include "samples/specular/arguments.h"

extern char** environ;

namespace spec::cli {
namespace {

namespace fs = std::filesystem;

// Runs `argv` (no shell between) with stdin from /dev/null; its exit status.
int runProgram(const std::vector<std::string>& argv) {
  std::vector<char*> pointers;
  for (const std::string& arg : argv) pointers.push_back(const_cast<char*>(arg.c_str()));
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", 0, 0);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, pointers[0], &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void prepareOutputFolder(const std::string& option, const std::string& folder) {
  if (folder.empty()) throw UsageError(option + ": the folder name is empty");
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(folder, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(fs::status(folder, ec))) throw UsageError(option + " " + folder + ": is not a folder");
    return;
  }
  fs::path parent = fs::path(folder).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec))
    throw UsageError(option + " " + folder + ": its parent folder " + parent.string() + " does not exist");
  if (!fs::create_directory(folder, ec) && ec)
    throw UsageError(option + " " + folder + ": cannot create it (" + ec.message() + ")");
}

bool ffmpegOnPath() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream folders(path);
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path candidate = fs::path(folder) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return true;
  }
  return false;
}

void encodeVideo(const std::string& folder, uint32_t first, const std::string& video) {
  image::writeFileAtomically(video, [&](const std::string& temporary) {
    const std::vector<std::string> argv = {
        "ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", "30",
        "-start_number", std::to_string(first), "-i", (fs::path(folder) / "frame_%05d.png").string(),
        // H.264 in yuv420p needs even sides.
        "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4",
        temporary};
    const int status = runProgram(argv);
    if (status != 0) fail("ffmpeg", "encoding " + video + " failed (exit status " + std::to_string(status) + ")");
  });
}

std::string formatMilliseconds(double milliseconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f ms", milliseconds);
  return text;
}

}  // namespace spec::cli

#include "engine/scene/gltf/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "engine/base/error.h"
#include "engine/scene/gltf/limits.h"

namespace spec::scene::gltf {

namespace {

std::optional<std::string> statusReason(const struct stat& status) {
  const mode_t type = status.st_mode & S_IFMT;
  if (type == S_IFDIR) return "is a directory, not a glTF file";
  if (type == S_IFIFO) return "is a FIFO, not a regular file";
  if (type == S_IFCHR) return "is a character device, not a regular file";
  if (type == S_IFBLK) return "is a block device, not a regular file";
  if (type == S_IFSOCK) return "is a socket, not a regular file";
  if (type != S_IFREG) return "is not a regular file";
  if (uint64_t(status.st_size) > kMaxFileBytes)
    return "is " + std::to_string(status.st_size) + " bytes, over the loader's limit of " +
           std::to_string(kMaxFileBytes) + " bytes";
  return std::nullopt;
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> unreadableReason(const std::string& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0)
    return errno == ENOENT || errno == ENOTDIR ? std::string("file not found")
                                               : "cannot be examined (" + std::string(std::strerror(errno)) + ")";
  return statusReason(status);
}

std::vector<uint8_t> readRegularFile(const std::string& path, const std::string& input) {
  // stat first, so a FIFO is refused without being opened; then open without
  // blocking and check the opened file again, in case the path changed between.
  if (std::optional<std::string> reason = unreadableReason(path)) fail(input, *reason);
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (file.fd < 0) fail(input, "cannot be opened for reading (" + std::string(std::strerror(errno)) + ")");
  struct stat status {};
  if (::fstat(file.fd, &status) != 0) fail(input, "cannot be examined (" + std::string(std::strerror(errno)) + ")");
  if (std::optional<std::string> reason = statusReason(status)) fail(input, *reason);

  std::vector<uint8_t> bytes(size_t(status.st_size));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail(input, "read failed (" + std::string(std::strerror(errno)) + ")");
    if (got == 0) break;  // shrank while being read: keep what is there
    done += size_t(got);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace spec::scene::gltf

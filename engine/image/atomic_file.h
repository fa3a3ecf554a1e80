#pragma once
// Writing output files so that a reader never sees a half-written one: the
// content goes to a temporary file beside the target, which is renamed over the
// target only once it is complete (rename within one folder is atomic on POSIX).
//
// - Only a missing path or a regular file is ever replaced. A symbolic link,
//   folder, device, FIFO or socket at the path is refused, not written
//   through: a rename would put a regular file in place of the link or the
//   device node (as root, `--out /dev/full` would replace the device).
// - Temporaries are named "<folder>/.<name>.tmp-<pid>-<n>": hidden, and ending
//   in a counter rather than the image extension, so a left-over one cannot
//   pass for a result.
// - While a write is in progress its temporary is registered, so that
//   removeTemporaryFiles() (async-signal-safe) can delete it from a signal
//   handler (see interrupt_cleanup.h).
#include <cstddef>
#include <functional>
#include <string>

namespace spec::image {

// The longest file name (last path component) an output may have: the
// temporary adds up to 24 characters to it and the file system allows 255.
inline constexpr size_t kMaxOutputNameLength = 231;

// The checks writeFileAtomically makes before it writes anything, for hosts
// that check every output path before any work. Throws spec::Error("<path>:
// ...") when the name is empty or too long, the folder does not exist, is
// not a folder or is not writable, or the path holds anything but a regular
// file (see above).
void checkOutputPath(const std::string& path);

// Calls write(temporaryPath), where temporaryPath is a fresh name in the folder
// of `path`. When write returns, the temporary file must exist; it is then
// renamed over `path`. When write throws, or produces no file, or the rename
// fails, the temporary file is removed and `path` is left as it was (the
// exception is rethrown, or a spec::Error is thrown). Runs checkOutputPath
// first.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write);

// Deletes the temporaries of the writes in progress (in any thread).
// Async-signal-safe: only atomic loads and unlink(2).
void removeTemporaryFiles();

}  // namespace spec::image

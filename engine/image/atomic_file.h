#pragma once
// Writing output files so that a reader never sees a half-written one: the
// content goes to a temporary file beside the target, which is renamed over the
// target only once it is complete (rename within one folder is atomic on POSIX).
#include <functional>
#include <string>

namespace spec::image {

// Calls write(temporaryPath), where temporaryPath is a fresh name in the folder
// of `path` with the same extension (some writers look at it). When write
// returns, the temporary file must exist; it is then renamed over `path`.
// When write throws, or produces no file, or the rename fails, the temporary
// file is removed and `path` is left as it was (the exception is rethrown, or
// a spec::Error is thrown). Throws spec::Error("<path>: ...") up front when the
// folder does not exist, is not a folder, or is not writable.
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write);

}  // namespace spec::image

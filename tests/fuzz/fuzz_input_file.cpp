#include "tests/fuzz/fuzz_input_file.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace spec::fuzz {
namespace {

namespace fs = std::filesystem;

fs::path& folder() {
  static fs::path path;
  return path;
}

void removeFolder() {
  std::error_code ignored;
  fs::remove_all(folder(), ignored);
}

const fs::path& privateFolder() {
  if (folder().empty()) {
    std::string pattern = (fs::temp_directory_path() / "specular-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      std::perror("specular fuzz: cannot create a temporary folder");
      std::abort();
    }
    folder() = pattern;
    std::atexit(removeFolder);
  }
  return folder();
}

}  // namespace

std::string writeInputFile(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = (privateFolder() / ("input" + extension)).string();
  FILE* file = std::fopen(path.c_str(), "wb");
  // A harness that cannot write its input tests nothing: stop loudly.
  if (!file || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

}  // namespace spec::fuzz

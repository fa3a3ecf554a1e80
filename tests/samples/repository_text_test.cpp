// The repository stands on its own: no comment, tolerance or document leans
// on notes kept outside it (a facts file or the shared folder of the machine
// it was written on); each fact is stated where it is used.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

bool isSourceText(const fs::path& path) {
  static const std::vector<std::string> extensions = {".h", ".cpp", ".inc", ".md", ".json", ".txt", ".cmake",
                                                      ".sh", ".glsl", ".comp", ".vert", ".frag", ".py"};
  const std::string name = path.filename().string();
  if (name == "CMakeLists.txt") return true;
  for (const std::string& extension : extensions)
    if (path.extension() == extension) return true;
  return false;
}

TEST(RepositoryText, CitesNoNotesOutsideTheRepository) {
  const char* root = std::getenv("SPECULAR_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "SPECULAR_SOURCE_DIR is set by tests/CMakeLists.txt";
  // Split so that this file does not match itself.
  const std::vector<std::string> forbidden = {std::string("FAC") + "TS.md", std::string("/work/") + "shared",
                                              std::string("shared/") + "STYLE", std::string("shared/") + "seed",
                                              std::string("shared/") + "ARCHITECTURE"};
  size_t scanned = 0;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind("build", 0) == 0 || name == "out" || name.rfind(".", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || !isSourceText(it->path())) continue;
    std::ifstream file(it->path());
    std::stringstream text;
    text << file.rdbuf();
    ++scanned;
    for (const std::string& word : forbidden)
      EXPECT_EQ(text.str().find(word), std::string::npos)
          << fs::relative(it->path(), root).string() << " cites " << word << "; state the fact there instead";
  }
  EXPECT_GT(scanned, 100u) << "the walk found the sources";
}

}  // namespace

#pragma once
// What the `specular` CLI tests check of a run: its stderr lines and the
// files it left.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace spec::testing {

inline size_t lineCount(const std::string& text) {
  size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

// Names of everything in `folder`, hidden files included, sorted.
inline std::vector<std::string> folderEntries(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline bool folderIsEmpty(const std::string& folder) { return std::filesystem::is_empty(folder); }

}  // namespace spec::testing

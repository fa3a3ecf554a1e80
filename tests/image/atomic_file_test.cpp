#include "engine/image/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/base/error.h"
#include "tests/image/temp_folder.h"

namespace spec::image {
namespace {

using test::TempFolder;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(AtomicFile, WriterSucceedsFileAppearsWithNoTemporaryLeft) {
  TempFolder folder;
  const std::string target = folder.file("out.png");
  std::string seenTemporary;
  writeFileAtomically(target, [&](const std::string& temporary) {
    seenTemporary = temporary;
    writeText(temporary, "content");
  });
  EXPECT_EQ(readText(target), "content");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.png"});
  // Same folder (so the rename is atomic) and same extension.
  EXPECT_EQ(std::filesystem::path(seenTemporary).parent_path(),
            std::filesystem::path(target).parent_path());
  EXPECT_EQ(std::filesystem::path(seenTemporary).extension(), ".png");
  EXPECT_NE(seenTemporary, target);
}

TEST(AtomicFile, WriterThrowsLeavesNoFileAndRethrows) {
  TempFolder folder;
  const std::string target = folder.file("out.exr");
  EXPECT_THROW(writeFileAtomically(target,
                                   [](const std::string& temporary) {
                                     writeText(temporary, "half writ");
                                     throw std::runtime_error("disk on fire");
                                   }),
               std::runtime_error);
  EXPECT_TRUE(folder.entries().empty());
}

TEST(AtomicFile, WriterThrowsKeepsThePreviousFile) {
  TempFolder folder;
  const std::string target = folder.file("out.txt");
  writeText(target, "old");
  EXPECT_THROW(writeFileAtomically(target,
                                   [](const std::string& temporary) {
                                     writeText(temporary, "new but broken");
                                     throw Error("writer failed");
                                   }),
               Error);
  EXPECT_EQ(readText(target), "old");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  TempFolder folder;
  const std::string target = folder.file("out.txt");
  writeText(target, "old");
  writeFileAtomically(target, [](const std::string& temporary) { writeText(temporary, "new"); });
  EXPECT_EQ(readText(target), "new");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, WriterThatWritesNothingIsAnError) {
  TempFolder folder;
  const std::string target = folder.file("out.txt");
  try {
    writeFileAtomically(target, [](const std::string&) {});
    FAIL() << "expected spec::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), target + ": the writer produced no file");
  }
  EXPECT_TRUE(folder.entries().empty());
}

TEST(AtomicFile, MissingFolderIsAClearError) {
  TempFolder folder;
  const std::string target = folder.file("no-such-folder/out.png");
  bool called = false;
  try {
    writeFileAtomically(target, [&](const std::string&) { called = true; });
    FAIL() << "expected spec::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              target + ": folder '" + folder.file("no-such-folder") + "' does not exist");
  }
  EXPECT_FALSE(called);
}

TEST(AtomicFile, FolderThatIsAFileIsAClearError) {
  TempFolder folder;
  writeText(folder.file("plain"), "x");
  const std::string target = folder.file("plain/out.png");
  try {
    writeFileAtomically(target, [](const std::string&) {});
    FAIL() << "expected spec::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), target + ": '" + folder.file("plain") + "' is not a folder");
  }
}

}  // namespace
}  // namespace spec::image

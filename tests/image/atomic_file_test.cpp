#include "engine/image/atomic_file.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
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
  // Same folder (so the rename is atomic); hidden, naming the target, and not
  // ending in its extension, so a left-over temporary cannot pass for a result.
  const std::filesystem::path temporary(seenTemporary);
  EXPECT_EQ(temporary.parent_path(), std::filesystem::path(target).parent_path());
  const std::string name = temporary.filename().string();
  EXPECT_EQ(name.rfind(".out.png.tmp-", 0), 0u) << name;
  EXPECT_NE(name.substr(name.size() - 4), ".png") << name;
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

// Writes through `write` must be refused before the writer runs, with `why`
// in the message, leaving what is at `target` as it was.
void expectRefused(const std::string& target, const std::string& why) {
  bool called = false;
  try {
    writeFileAtomically(target, [&](const std::string& temporary) {
      called = true;
      writeText(temporary, "new");
    });
    FAIL() << "expected spec::Error for " << target;
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(target + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
  EXPECT_FALSE(called);
}

// A rename would replace the link itself with a regular file; the link and the
// file it points to both stay as they were.
TEST(AtomicFile, RefusesASymbolicLinkAndLeavesLinkAndTargetAlone) {
  TempFolder folder;
  writeText(folder.file("real.png"), "old");
  std::filesystem::create_symlink("real.png", folder.file("link.png"));
  expectRefused(folder.file("link.png"), "is a symbolic link");
  EXPECT_TRUE(std::filesystem::is_symlink(folder.file("link.png")));
  EXPECT_EQ(readText(folder.file("real.png")), "old");
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"link.png", "real.png"}));
  // A dangling link is refused too: writing would create a file in its place.
  std::filesystem::create_symlink("nowhere.png", folder.file("dangling.png"));
  expectRefused(folder.file("dangling.png"), "is a symbolic link");
}

// As a FIFO stands for any non-regular file (a device node such as /dev/full
// behaves the same, but only root may create one).
TEST(AtomicFile, RefusesAFifoAndLeavesItAFifo) {
  TempFolder folder;
  ASSERT_EQ(::mkfifo(folder.file("pipe.csv").c_str(), 0600), 0);
  expectRefused(folder.file("pipe.csv"), "is not a regular file");
  EXPECT_TRUE(std::filesystem::is_fifo(folder.file("pipe.csv")));
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"pipe.csv"});
}

TEST(AtomicFile, RefusesAFolder) {
  TempFolder folder;
  std::filesystem::create_directory(folder.file("sub.png"));
  expectRefused(folder.file("sub.png"), "is a folder");
  EXPECT_TRUE(std::filesystem::is_directory(folder.file("sub.png")));
}

// The file system's limit (255 bytes a name) would surface as a bare
// "File name too long" from the standard library; the check names the path
// and the limit, leaving room for the temporary's suffix.
TEST(AtomicFile, TooLongANameIsAClearErrorNamingThePath) {
  TempFolder folder;
  const std::string target = folder.file(std::string(300, 'a') + ".png");
  expectRefused(target, "file name of 304 characters is too long (at most " +
                            std::to_string(kMaxOutputNameLength) + ")");
  // A path beyond PATH_MAX (4096) made of short folder names.
  std::string deep = folder.file("");
  while (deep.size() < 5000) deep += "abcdefgh/";
  expectRefused(deep + "x.png", "characters is too long (at most 4095)");
  // The longest name allowed still works, temporary suffix included.
  const std::string longest = folder.file(std::string(kMaxOutputNameLength - 4, 'b') + ".png");
  writeFileAtomically(longest, [](const std::string& temporary) { writeText(temporary, "ok"); });
  EXPECT_EQ(readText(longest), "ok");
}

TEST(AtomicFile, CheckOutputPathWritesNothing) {
  TempFolder folder;
  EXPECT_NO_THROW(checkOutputPath(folder.file("fresh.exr")));
  writeText(folder.file("old.exr"), "old");
  EXPECT_NO_THROW(checkOutputPath(folder.file("old.exr")));
  EXPECT_THROW(checkOutputPath(folder.file("missing/x.exr")), Error);
  EXPECT_THROW(checkOutputPath(folder.file("")), Error);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"old.exr"});
  EXPECT_EQ(readText(folder.file("old.exr")), "old");
}

}  // namespace
}  // namespace spec::image

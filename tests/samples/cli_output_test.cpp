// What `specular` does with its output paths: each one is checked before any
// work, no two may name the same file, only regular files are replaced, and a
// run killed while writing leaves nothing behind.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/samples/cli_checks.h"
#include "tests/samples/cli_runner.h"

namespace spec::testing {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  return text;
}

// The error line names the option, the path and the problem; nothing rendered
// (the scene line is the first thing a render prints).
void expectRefusedBeforeWork(const CliRun& run, const std::string& mentioned, const std::string& problem) {
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find(mentioned), std::string::npos) << run.err;
  EXPECT_NE(run.err.find(problem), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("scene:"), std::string::npos) << "rendered before refusing: " << run.out;
}

TEST(SpecularCliOutput, AMissingFolderForAnyOutputIsRefusedBeforeRendering) {
  const std::string folder = freshTestFolder("output-missing-folder");
  const std::string mask = folder + "/missing/m.png";
  expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out", folder + "/x.png", "--out-mask", mask}),
                          "--out-mask " + mask, "does not exist");
  expectRefusedBeforeWork(runCli({"solve", "--size", "16x16", "--out", folder + "/missing/rows.csv"}),
                          "--out " + folder + "/missing/rows.csv", "does not exist");
  const CliRun compare = runCli({"compare", folder + "/a.exr", folder + "/b.exr", "--out-diff", folder + "/no/d.png"});
  EXPECT_EQ(compare.exitCode, 2) << compare.err;
  EXPECT_NE(compare.err.find("--out-diff " + folder + "/no/d.png"), std::string::npos) << compare.err;
  // A folder without write permission; root may write anywhere, so this case
  // only exists for other users.
  if (::geteuid() != 0) {
    fs::create_directory(folder + "/locked");
    fs::permissions(folder + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
    expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out", folder + "/locked/x.png"}),
                            "--out " + folder + "/locked/x.png", "is not writable");
    fs::permissions(folder + "/locked", fs::perms::owner_all);
    fs::remove(folder + "/locked");
  }
  EXPECT_TRUE(folderIsEmpty(folder));
}

TEST(SpecularCliOutput, TwoOutputsNamingTheSameFileAreRefused) {
  const std::string folder = freshTestFolder("output-same-file");
  fs::create_directory(folder + "/sub");
  const std::string picture = folder + "/x.png";
  for (const std::string& mask : {picture, folder + "/./x.png", folder + "/sub/../x.png"})
    expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out-mask", mask, "--out", picture}),
                            "--out-mask " + mask, "names the same file as --out " + picture);
  // Through a hard link too, once the file exists.
  std::ofstream(picture) << "old";
  fs::create_hard_link(picture, folder + "/alias.png");
  expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out", picture, "--out-mask", folder + "/alias.png"}),
                          "--out-mask", "names the same file");
  EXPECT_EQ(readText(picture), "old");
  // compare's difference image must not replace its mask input.
  const CliRun compare = runCli({"compare", folder + "/a.exr", folder + "/b.exr", "--mask", picture, "--out-diff",
                                 folder + "/sub/../x.png"});
  EXPECT_EQ(compare.exitCode, 2) << compare.err;
  EXPECT_NE(compare.err.find("names the same file as --mask " + picture), std::string::npos) << compare.err;
  EXPECT_EQ(readText(picture), "old");
  EXPECT_EQ(folderEntries(folder), (std::vector<std::string>{"alias.png", "sub", "x.png"}));
}

// A rename over a link, FIFO or device would put a regular file in its place
// (as root, `solve --out /dev/full` replaced the device node). A FIFO and links
// stand for them here: this test must not risk a real device.
TEST(SpecularCliOutput, OnlyRegularFilesAreReplaced) {
  const std::string folder = freshTestFolder("output-non-regular");
  std::ofstream(folder + "/real.csv") << "old";
  fs::create_symlink("real.csv", folder + "/link.csv");
  fs::create_symlink("/dev/null", folder + "/device.png");
  ASSERT_EQ(::mkfifo((folder + "/pipe.csv").c_str(), 0600), 0);
  expectRefusedBeforeWork(runCli({"solve", "--size", "16x16", "--out", folder + "/link.csv"}),
                          "--out " + folder + "/link.csv", "is a symbolic link");
  expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out", folder + "/device.png"}),
                          "--out " + folder + "/device.png", "is a symbolic link");
  expectRefusedBeforeWork(runCli({"solve", "--size", "16x16", "--out", folder + "/pipe.csv"}),
                          "--out " + folder + "/pipe.csv", "is not a regular file");
  EXPECT_TRUE(fs::is_symlink(folder + "/link.csv"));
  EXPECT_TRUE(fs::is_symlink(folder + "/device.png"));
  EXPECT_TRUE(fs::is_fifo(folder + "/pipe.csv"));
  EXPECT_EQ(readText(folder + "/real.csv"), "old");
  EXPECT_EQ(folderEntries(folder), (std::vector<std::string>{"device.png", "link.csv", "pipe.csv", "real.csv"}));
}

// The file system's "File name too long" must not reach the user as a bare
// standard-library message ("unexpected error: ...").
TEST(SpecularCliOutput, TooLongAFileNameIsAOneLineErrorNamingThePath) {
  const std::string folder = freshTestFolder("output-long-name");
  const std::string name = folder + "/" + std::string(300, 'n');
  expectRefusedBeforeWork(runCli({"render", "--size", "16x16", "--out", name + ".png"}), "--out " + name + ".png",
                          "file name of 304 characters is too long");
  expectRefusedBeforeWork(runCli({"solve", "--size", "16x16", "--out", name + ".csv"}), "--out " + name + ".csv",
                          "too long");
  const CliRun input = runCli({"render", "--size", "16x16", "--scene", name + ".gltf", "--out", folder + "/x.png"});
  EXPECT_EQ(input.exitCode, 1) << input.err;
  EXPECT_EQ(lineCount(input.err), 1u) << input.err;
  EXPECT_EQ(input.err.find("unexpected error"), std::string::npos) << input.err;
  EXPECT_NE(input.err.find(name + ".gltf"), std::string::npos) << input.err;
  EXPECT_TRUE(folderIsEmpty(folder));
}

// Killed while it writes a large EXR, the tool removes the temporary (which
// is hidden and does not end in .exr), says it was interrupted and dies of the
// signal, so a shell sees 143. The render is large enough that its write takes
// a good fraction of a second; the test signals once the temporary appears.
TEST(SpecularCliOutput, SigtermWhileWritingLeavesNoPartialFile) {
  const std::string folder = freshTestFolder("output-interrupted");
  CliProcess run({"render", "--method", "embree", "--bounces", "0", "--threads", "2", "--size", "1024x1024",
                  "--out", folder + "/big.exr"});
  std::string temporary;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  while (temporary.empty() && run.running() && std::chrono::steady_clock::now() < deadline) {
    for (const std::string& entry : folderEntries(folder))
      if (entry.rfind(".big.exr.tmp-", 0) == 0) temporary = entry;
    if (temporary.empty()) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_FALSE(temporary.empty()) << "the temporary never appeared; the run ended first";
  EXPECT_NE(temporary.substr(temporary.size() - 4), ".exr") << temporary;
  run.signal(SIGTERM);
  const CliRun end = run.wait();
  EXPECT_EQ(end.exitCode, 128 + SIGTERM) << end.err;
  EXPECT_NE(end.err.find("specular: interrupted by SIGTERM (no partial output is left)"), std::string::npos)
      << end.err;
  EXPECT_TRUE(folderIsEmpty(folder)) << "left: " << folderEntries(folder).front();
}

}  // namespace
}  // namespace spec::testing

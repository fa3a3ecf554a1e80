// `specular demo` as a user runs it: bad options are one line naming the
// option, exit code 2 and nothing written; a short run writes its numbered
// frames, the contact sheet and the time summary.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/samples/cli_checks.h"
#include "tests/samples/cli_runner.h"

namespace spec::testing {
namespace {

namespace fs = std::filesystem;

void expectUsageError(const std::vector<std::string>& args, const std::string& option, const std::string& folder) {
  const CliRun run = runCli(args);
  std::string shown;
  for (const std::string& arg : args) shown += arg + " ";
  EXPECT_EQ(run.exitCode, 2) << shown << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << shown << run.err;
  EXPECT_NE(run.err.find(option), std::string::npos) << shown << run.err;
  EXPECT_EQ(run.out.find("frame "), std::string::npos) << "rendered before refusing: " << run.out;
  EXPECT_TRUE(folderIsEmpty(folder)) << shown;
}

TEST(SpecularDemoCli, NonsenseValuesAreOneLineNamingTheOption) {
  const std::string folder = freshTestFolder("demo-bad-values");
  const std::string out = folder + "/frames";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--frames", "0"}, "--frames"},        {{"--frames", "abc"}, "--frames"},
      {{"--frames", "10001"}, "--frames"},    {{"--frames", "3.5"}, "--frames"},
      {{"--first", "-1"}, "--first"},         {{"--first", "1e3"}, "--first"},
      {{"--size", "0x10"}, "--size"},         {{"--size", "64"}, "--size"},
      {{"--size", "5000x10"}, "--size"},      {{"--method", "raytrace"}, "--method"},
      {{"--method"}, "--method"},             {{"--threads", "-2"}, "--threads"},
      {{"--tolerance", "nan"}, "--tolerance"}, {{"--bogus"}, "--bogus"},
      {{"--compare", "--size", "4096x16"}, "--size"},
  };
  for (const auto& [options, named] : cases) {
    std::vector<std::string> args = {"demo", "--out", out};
    args.insert(args.end(), options.begin(), options.end());
    expectUsageError(args, named, folder);
  }
  // The output folder: a file, or a folder whose parent does not exist.
  std::ofstream(folder + "/file.txt") << "x";
  const CliRun onFile = runCli({"demo", "--frames", "1", "--out", folder + "/file.txt"});
  EXPECT_EQ(onFile.exitCode, 2) << onFile.err;
  EXPECT_NE(onFile.err.find("--out " + folder + "/file.txt: is not a folder"), std::string::npos) << onFile.err;
  const CliRun noParent = runCli({"demo", "--frames", "1", "--out", folder + "/missing/frames"});
  EXPECT_EQ(noParent.exitCode, 2) << noParent.err;
  EXPECT_NE(noParent.err.find("does not exist"), std::string::npos) << noParent.err;
  EXPECT_EQ(folderEntries(folder), std::vector<std::string>{"file.txt"});
}

TEST(SpecularDemoCli, AShortRunWritesNumberedFramesAContactSheetAndTheSummary) {
  const std::string folder = freshTestFolder("demo-short-run");
  const std::string out = folder + "/clip";
  const CliRun run = runCli({"demo", "--frames", "2", "--first", "7", "--size", "48x32", "--method", "none",
                             "--validate", "--out", out});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("frame 7: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("frame 8: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("none: 2 frames, frame time median "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(", p95 "), std::string::npos) << run.out;
  std::vector<std::string> expected = {"contact_sheet.png", "frame_00007.png", "frame_00008.png"};
  // An MP4 too where ffmpeg is on PATH (folderEntries sorts the names).
  if (run.out.find("wrote " + out + "/demo.mp4") != std::string::npos) expected.insert(expected.begin() + 1, "demo.mp4");
  EXPECT_EQ(folderEntries(out), expected);
}

// Without a display, --window is one line naming it (exit 1), after the
// options were checked (exit 2 for nonsense); nothing is written.
TEST(SpecularDemoCli, WindowWithoutADisplayIsAOneLineError) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  const std::string folder = freshTestFolder("demo-window");
  const CliRun run = runCli({"demo", "--window", "--size", "64x36"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find("--window: no display"), std::string::npos) << run.err;
  const CliRun writes = runCli({"demo", "--window", "--out", folder + "/x"});
  EXPECT_EQ(writes.exitCode, 2) << writes.err;
  EXPECT_NE(writes.err.find("--out: --window shows frames live and writes none"), std::string::npos) << writes.err;
  const CliRun help = runCli({"demo", "--window", "--help"});
  EXPECT_EQ(help.exitCode, 0) << help.err;
  EXPECT_NE(help.out.find("Space pause"), std::string::npos) << help.out;
  EXPECT_TRUE(folderIsEmpty(folder));
#ifdef SPECULAR_DEMO_WINDOW_PATH
  EXPECT_TRUE(fs::exists(SPECULAR_DEMO_WINDOW_PATH)) << "the windowed program is built beside specular";
#endif
}

}  // namespace
}  // namespace spec::testing

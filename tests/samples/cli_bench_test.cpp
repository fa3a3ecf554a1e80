// `specular bench` as a user runs it: --quick writes results of the promised
// form (JSON that parses with every figure carrying a unit and the machine,
// CSV with its columns, PNG plots that decode); bad options write nothing.
// Speed is not checked here: a benchmark's figures come from its own runs.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/image/png_io.h"
#include "tests/samples/cli_checks.h"
#include "tests/samples/cli_runner.h"

namespace spec::testing {
namespace {

namespace fs = std::filesystem;

std::string readFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

TEST(SpecularBench, QuickRunWritesResultsOfThePromisedForm) {
  const std::string folder = freshTestFolder("bench-quick") + "/results";  // made by the tool
  const CliRun run = runCli({"bench", "--quick", "--repeats", "1", "--size", "128x128", "--out", folder});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("exact"), std::string::npos) << "the table names the variants";

  const nlohmann::json doc = nlohmann::json::parse(readFile(folder + "/results.json"));
  for (const char* key : {"device", "driver", "host", "cpu", "cores", "vulkan"})
    EXPECT_TRUE(doc["machine"].contains(key)) << key;
  EXPECT_FALSE(doc["machine"]["device"].get<std::string>().empty());
  ASSERT_TRUE(doc["figures"].is_array());
  std::set<std::string> sections, variants;
  for (const nlohmann::json& f : doc["figures"]) {
    EXPECT_FALSE(f["unit"].get<std::string>().empty()) << f.dump();
    EXPECT_TRUE(f["value"].is_number() || f["value"].is_null()) << f.dump();
    sections.insert(f["section"].get<std::string>());
    variants.insert(f["variant"].get<std::string>());
  }
  for (const char* s : {"frame", "pass", "sweep", "scaling", "startup", "rules"}) EXPECT_TRUE(sections.count(s)) << s;
  for (const char* v : {"none", "envmap 128", "envmap 256", "envmap 256 parallax", "exact", "exact fixed 8", "rh06",
                        "embree 1 thread", "robust"})
    EXPECT_TRUE(variants.count(v)) << v;

  std::istringstream csv(readFile(folder + "/results.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  const std::vector<std::string> header = splitCsvLine(line);
  EXPECT_EQ(header, (std::vector<std::string>{"section", "variant", "scene", "parameter_name", "parameter",
                                              "metric", "value", "unit"}));
  size_t rows = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(splitCsvLine(line).size(), header.size()) << line;
    rows++;
  }
  EXPECT_EQ(rows, doc["figures"].size());

  for (const char* plot : {"time_vs_error.png", "time_vs_vertices.png", "pass_cost.png"}) {
    const image::ImageRGBA8 png = image::readPng(folder + "/" + plot);
    EXPECT_GT(png.width, 100u) << plot;
    EXPECT_GT(png.height, 100u) << plot;
  }
  for (const std::string& name : folderEntries(folder)) EXPECT_NE(name[0], '.') << "a temporary was left: " << name;
}

TEST(SpecularBench, BadOptionsAreOneLineErrorsAndWriteNothing) {
  const std::string root = freshTestFolder("bench-bad");
  const std::string out = root + "/out";
  std::ofstream(root + "/file") << "not a folder";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"bench", "--quick"}, "--out"},
      {{"bench", "--repeats", "0", "--out", out}, "--repeats 0"},
      {{"bench", "--repeats", "many", "--out", out}, "--repeats many"},
      {{"bench", "--size", "0x10", "--out", out}, "--size 0x10"},
      {{"bench", "--fast", "--out", out}, "--fast"},
      {{"bench", "--out", root + "/file"}, "not a folder"},
      {{"bench", "--out", root + "/missing/deeper"}, "--out"},
      {{"bench", "--scene", root + "/absent.gltf", "--out", out}, "absent.gltf"},
  };
  for (const auto& [args, mentioned] : cases) {
    const CliRun run = runCli(args);
    EXPECT_NE(run.exitCode, 0) << args.back();
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(mentioned), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out)) << "nothing is created for a bad option: " << run.err;
  }
}

TEST(SpecularBench, HelpNamesEveryOption) {
  const CliRun run = runCli({"bench", "--help"});
  EXPECT_EQ(run.exitCode, 0);
  for (const char* option : {"--scene", "--quick", "--repeats", "--size", "--out", "--device"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace spec::testing

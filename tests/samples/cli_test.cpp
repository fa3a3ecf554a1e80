// The `specular` tool as a user runs it: every bad input gets one line on
// stderr naming the input, a non-zero exit code and no output file; good runs
// write the images they promise.
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/image/compare.h"
#include "engine/image/exr_io.h"
#include "engine/image/png_io.h"
#include "engine/scene/gltf_writer.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "tests/samples/cli_checks.h"
#include "tests/samples/cli_runner.h"

namespace spec::testing {
namespace {

namespace fs = std::filesystem;

struct BadArguments {
  std::vector<std::string> args;
  std::string mentioned;  // the error line must name this
};

TEST(SpecularCli, HelpDescribesEveryRenderOption) {
  const CliRun run = runCli({"render", "--help"});
  EXPECT_EQ(run.exitCode, 0);
  for (const char* option : {"--scene", "--size", "--eye", "--target", "--up", "--fov", "--camera", "--out",
                             "--out-mask", "--method", "--validate", "--device", "--exposure", "--tonemap",
                             "--shadow-size", "--shadow-focus"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  EXPECT_EQ(run.out.find("--cpu"), std::string::npos) << "--cpu is solve's alone";
  const CliRun solve = runCli({"solve", "--help"});
  EXPECT_NE(solve.out.find("--cpu"), std::string::npos);
  const CliRun top = runCli({"--help"});
  EXPECT_EQ(top.exitCode, 0);
  for (const char* command : {"render", "solve", "compare"}) EXPECT_NE(top.out.find(command), std::string::npos);
}

TEST(SpecularCli, NonsenseOptionValuesAreUsageErrors) {
  const std::string folder = freshTestFolder("bad-options");
  const std::string out = folder + "/image.png";
  const std::vector<BadArguments> cases = {
      {{"render", "--size", "0x5", "--out", out}, "--size 0x5"},
      {{"render", "--size", "abc", "--out", out}, "--size abc"},
      {{"render", "--size", "100000x10", "--out", out}, "--size 100000x10"},
      {{"render", "--fov", "400", "--out", out}, "--fov 400"},
      {{"render", "--fov", "0", "--out", out}, "--fov 0"},
      {{"render", "--fov", "nan", "--out", out}, "--fov nan"},
      {{"render", "--eye", "1,2", "--out", out}, "--eye 1,2"},
      {{"render", "--eye", "0,0,0", "--target", "0,0,0", "--out", out}, "--eye"},
      {{"render", "--up", "0,0,-1", "--eye", "0,0,5", "--target", "0,0,0", "--out", out}, "--up"},
      {{"render", "--method", "magic", "--out", out}, "--method magic"},
      {{"render", "--device", "-1", "--out", out}, "--device -1"},
      {{"render", "--bounces", "99", "--out", out}, "--bounces 99"},
      {{"render", "--camera", "nosuch", "--out", out}, "--camera nosuch"},
      {{"render", "--out", folder + "/image.jpg"}, "image.jpg"},
      {{"render", "--frobnicate", "--out", out}, "--frobnicate"},
      {{"render", "--size"}, "--size"},
      {{"frobnicate"}, "frobnicate"},
      // Lenient parsing: every component must be there, whole, finite.
      {{"render", "--eye", "1,2,3,", "--out", out}, "--eye 1,2,3,"},
      {{"render", "--eye", ",1,2,3", "--out", out}, "--eye ,1,2,3"},
      {{"render", "--eye", "1,,3", "--out", out}, "--eye 1,,3"},
      {{"render", "--eye", "1,2,3,4", "--out", out}, "--eye 1,2,3,4"},
      {{"render", "--eye", "1, 2,3", "--out", out}, "--eye 1, 2,3"},
      {{"render", "--target", "1e999,0,0", "--out", out}, "--target 1e999,0,0"},
      {{"render", "--up", "nan,1,0", "--out", out}, "--up nan,1,0"},
      {{"render", "--fov", "inf", "--out", out}, "--fov inf"},
      {{"render", "--fov", "1e-30", "--out", out}, "--fov 1e-30"},
      {{"render", "--fov", "179.5", "--out", out}, "--fov 179.5"},
      {{"render", "--fov", "180", "--out", out}, "--fov 180"},
      {{"render", "--fov", "45 ", "--out", out}, "--fov 45 "},
      {{"render", "--exposure", "1e999", "--out", out}, "--exposure 1e999"},
      {{"render", "--exposure", "100", "--out", out}, "--exposure 100"},
      {{"render", "--tolerance", "0", "--out", out}, "--tolerance 0"},
      {{"render", "--tolerance", "nan", "--out", out}, "--tolerance nan"},
      {{"render", "--max-iterations", "1e3", "--out", out}, "--max-iterations 1e3"},
      {{"render", "--max-iterations", "99999999999999999999", "--out", out}, "--max-iterations 9999"},
      {{"render", "--threads", "-1", "--out", out}, "--threads -1"},
      {{"render", "--threads", "1.5", "--out", out}, "--threads 1.5"},
      {{"render", "--threads", " 2", "--out", out}, "--threads  2"},
      {{"render", "--envmap-size", "100000", "--out", out}, "--envmap-size 100000"},
      {{"render", "--shadow-size", "8", "--out", out}, "--shadow-size 8"},
      {{"render", "--shadow-size", "16384", "--out", out}, "--shadow-size 16384"},
      {{"render", "--shadow-focus", "-1", "--out", out}, "--shadow-focus -1"},
      {{"render", "--shadow-focus", "nan", "--out", out}, "--shadow-focus nan"},
      {{"render", "--shadow-focus", "9", "--out", out}, "--shadow-focus 9"},
      {{"render", "--size", "100000x100000", "--out", out}, "--size 100000x100000"},
      {{"render", "--size", "512x", "--out", out}, "--size 512x"},
      {{"render", "--size", "512x512x2", "--out", out}, "--size 512x512x2"},
      {{"render", "--size", "-512x512", "--out", out}, "--size -512x512"},
      {{"render", "--compare", "--out", folder + "/sheet.exr"}, "--out"},
      {{"render", "--compare", "--size", "8192x64", "--out", out}, "--size 8192x64"},
      {{"render", "--compare", "--out-mask", folder + "/m.png", "--out", out}, "--out-mask"},
      // The renderer solves through the module's API, on the GPU only.
      {{"render", "--cpu", "--out", out}, "solve --cpu"},
      {{"solve", "--out", folder + "/rows.txt"}, "--out " + folder + "/rows.txt"},
      {{"compare", "a.exr", "b.exr", "--out-diff", folder + "/d.exr"}, "--out-diff " + folder + "/d.exr"},
  };
  for (const BadArguments& bad : cases) {
    const CliRun run = runCli(bad.args);
    EXPECT_EQ(run.exitCode, 2) << bad.mentioned << ": " << run.err;
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(bad.mentioned), std::string::npos) << run.err;
  }
  EXPECT_TRUE(folderIsEmpty(folder));
}

TEST(SpecularCli, BadSceneFilesFailWithOneLineAndNoOutput) {
  const std::string folder = freshTestFolder("bad-scenes");
  const std::string malformed = folder + "/malformed.gltf";
  std::ofstream(malformed) << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ { ";
  const std::string missing = folder + "/missing.gltf";
  const std::string out = folder + "/image.exr";
  for (const std::string& scene : {missing, malformed}) {
    const CliRun run = runCli({"render", "--scene", scene, "--size", "32x32", "--out", out});
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(scene), std::string::npos) << run.err;
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove(malformed);
  EXPECT_TRUE(folderIsEmpty(folder));
}

// A scene the loader accepts but a later stage refuses (a mirror torus is not
// star-shaped around any point): the error still names the file, as the
// loader's own errors do.
TEST(SpecularCli, ErrorsFoundAfterLoadingNameTheSceneFile) {
  const std::string folder = freshTestFolder("post-load-errors");
  scene::Scene torus;
  const uint32_t mirror = scene::addMaterial(torus, "mirror", glm::vec3(0.9f), 1.0f, 0.0f);
  scene::addMeshInstance(torus, "mirror torus", scene::makeTorus(1.0f, 0.3f, 32, 16), mirror,
                         glm::mat4(1.0f));
  const std::string path = folder + "/torus.gltf";
  scene::writeGltf(torus, path, scene::GltfContainer::EmbeddedBuffer);
  const std::string out = folder + "/torus.png";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", "--scene", path, "--size", "32x32", "--out", out},
        std::vector<std::string>{"solve", "--scene", path, "--size", "32x32", "--out", folder + "/t.csv"}}) {
    const CliRun run = runCli(args);
    EXPECT_EQ(run.exitCode, 1) << run.err;
    // The device line comes first; the error is the one line after it.
    const std::string prefix = "specular " + args[0] + ": ";
    const size_t error = run.err.find(prefix);
    ASSERT_NE(error, std::string::npos) << run.err;
    EXPECT_EQ(lineCount(run.err.substr(error)), 1u) << run.err;
    EXPECT_EQ(run.err.compare(error, prefix.size() + path.size() + 2, prefix + path + ": "), 0) << run.err;
    EXPECT_NE(run.err.find("mirror torus", error), std::string::npos) << run.err;
  }
  fs::remove(path);
  EXPECT_TRUE(folderIsEmpty(folder));
}

// An index past the devices there are is found only once Vulkan is up: the
// error still names the option the user typed, not an internal field.
TEST(SpecularCli, ADeviceIndexPastTheDevicesNamesTheOption) {
  const std::string folder = freshTestFolder("device-index");
  const CliRun run = runCli({"render", "--device", "64", "--size", "16x16", "--out", folder + "/x.png"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find("--device: device index 64 is out of range"), std::string::npos) << run.err;
  EXPECT_TRUE(folderIsEmpty(folder));
}

// A FIFO (or a device such as /dev/zero) as the scene would be read until it
// ends, that is forever: it is refused at once.
TEST(SpecularCli, ASceneThatIsNotARegularFileIsRefusedAtOnce) {
  const std::string folder = freshTestFolder("fifo-scene");
  const std::string scene = folder + "/scene.gltf";
  ASSERT_EQ(::mkfifo(scene.c_str(), 0600), 0);
  CliProcess process({"render", "--scene", scene, "--size", "16x16", "--out", folder + "/x.png"});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (process.running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_FALSE(process.running()) << "still reading the FIFO after 30 s";
  const CliRun run = process.wait();
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find(scene + ": not a regular file"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder + "/x.png"));
}

// Raster and reference render the built-in scene with the same camera; without
// reflections (bounces 0) they must cover the same pixels and agree in mean
// brightness: shadow-map filtering against exact shadows is the only known
// difference, a few percent of edge pixels.
TEST(SpecularCli, BuiltinSceneRasterMatchesReferenceCoverageAndBrightness) {
  const std::string folder = freshTestFolder("builtin");
  const std::string raster = folder + "/raster.exr";
  const std::string reference = folder + "/reference.exr";
  const std::string mask = folder + "/mask.png";
  const CliRun rasterRun = runCli(
      {"render", "--scene", "builtin", "--size", "160x120", "--method", "none", "--validate", "--out", raster,
       "--out-mask", mask});
  ASSERT_EQ(rasterRun.exitCode, 0) << rasterRun.err;
  EXPECT_NE(rasterRun.err.find("validation on (with synchronization)"), std::string::npos)
      << "--validate runs the checks the tests run: " << rasterRun.err;
  EXPECT_NE(rasterRun.out.find("triangles"), std::string::npos);
  EXPECT_NE(rasterRun.out.find("gpu pass forward"), std::string::npos);
  const CliRun referenceRun = runCli({"render", "--scene", "builtin", "--size", "160x120", "--method",
                                      "embree", "--bounces", "0", "--out", reference});
  ASSERT_EQ(referenceRun.exitCode, 0) << referenceRun.err;

  const image::ImageRGBA a = image::readExr(raster);
  const image::ImageRGBA b = image::readExr(reference);
  ASSERT_EQ(a.width, 160u);
  ASSERT_EQ(a.height, 120u);
  double coveredA = 0, coveredB = 0, brightA = 0, brightB = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    coveredA += a.pixels[i].a > 0.0f;
    coveredB += b.pixels[i].a > 0.0f;
    brightA += (a.pixels[i].r + a.pixels[i].g + a.pixels[i].b) / 3.0;
    brightB += (b.pixels[i].r + b.pixels[i].g + b.pixels[i].b) / 3.0;
  }
  const double pixels = double(a.pixels.size());
  EXPECT_GT(coveredA / pixels, 0.95) << "the room fills the default view";
  EXPECT_NEAR(coveredA / pixels, coveredB / pixels, 0.005);
  EXPECT_GT(brightA / pixels, 0.01) << "the scene is lit";
  EXPECT_NEAR(brightA / brightB, 1.0, 0.03);

  const image::Mask reflector = image::readMaskPng(mask);
  double masked = 0;
  for (uint8_t v : reflector.values) masked += v;
  EXPECT_GT(masked / pixels, 0.02) << "the teapot body is visible";
  EXPECT_LT(masked / pixels, 0.5);
}

// --shadow-size sets the host's shadow maps: the raster's shadows come closer
// to the reference's exact ones as the maps get finer.
TEST(SpecularCli, FinerShadowMapsComeCloserToTheReference) {
  const std::string folder = freshTestFolder("shadow_size");
  const std::string reference = folder + "/reference.exr";
  const CliRun referenceRun = runCli({"render", "--scene", "builtin", "--size", "160x120", "--method",
                                      "embree", "--bounces", "0", "--out", reference});
  ASSERT_EQ(referenceRun.exitCode, 0) << referenceRun.err;
  const image::ImageRGBA b = image::readExr(reference);
  double error[2] = {0, 0};
  const char* sizes[2] = {"32", "2048"};
  for (int k = 0; k < 2; ++k) {
    const std::string raster = folder + "/raster" + sizes[k] + ".exr";
    const CliRun run = runCli({"render", "--scene", "builtin", "--size", "160x120", "--method", "none",
                               "--shadow-size", sizes[k], "--validate", "--out", raster});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const image::ImageRGBA a = image::readExr(raster);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    error[k] = image::compareImages(a, b).linearMeanAbsError;
  }
  EXPECT_LT(error[1], 0.8 * error[0]) << "32: " << error[0] << ", 2048: " << error[1];
}

// --shadow-focus: the finer layer over the teapot's surroundings brings the
// shadows there closer to the reference's exact ones (the built-in view shows
// the table round the teapot), and a point outside it still reads the whole
// room's layer (the overview shows the floor's shadows; with the focus layer
// only, they vanished: error 0.042 against 0.00045).
TEST(SpecularCli, ShadowFocusSharpensShadowsNearTheReflectorAndKeepsTheRest) {
  const std::string folder = freshTestFolder("shadow_focus");
  for (const char* camera : {"default", "overview"}) {
    const std::string reference = folder + "/reference_" + camera + ".exr";
    const CliRun referenceRun = runCli({"render", "--scene", "builtin", "--camera", camera, "--size", "160x120",
                                        "--method", "embree", "--bounces", "0", "--out", reference});
    ASSERT_EQ(referenceRun.exitCode, 0) << referenceRun.err;
    const image::ImageRGBA b = image::readExr(reference);
    double error[2] = {0, 0};
    const char* margins[2] = {"0", "0.5"};
    for (int k = 0; k < 2; ++k) {
      const std::string raster = folder + "/raster_" + camera + margins[k] + ".exr";
      const CliRun run = runCli({"render", "--scene", "builtin", "--camera", camera, "--size", "160x120", "--method",
                                 "none", "--shadow-focus", margins[k], "--validate", "--out", raster});
      ASSERT_EQ(run.exitCode, 0) << run.err;
      const image::ImageRGBA a = image::readExr(raster);
      ASSERT_EQ(a.pixels.size(), b.pixels.size());
      error[k] = image::compareImages(a, b).linearMeanAbsError;
    }
    // Measured: default 0.00076 without, 0.00044 with; overview 0.00056, 0.00045.
    if (std::string(camera) == "default") EXPECT_LT(error[1], 0.8 * error[0]) << error[0] << ", " << error[1];
    else EXPECT_LT(error[1], 1.1 * error[0]) << error[0] << ", " << error[1];
  }
}

// `solve` writes one row per solved vertex with the documented header, the same
// rows from the compute shader and the CPU twin, and refuses nonsense limits.
TEST(SpecularCli, SolveWritesTheDocumentedCsvOnGpuAndCpu) {
  const std::string folder = freshTestFolder("solve");
  std::vector<std::vector<std::string>> tables;
  for (const char* device : {"--validate", "--cpu"}) {
    const std::string csv = folder + "/solve" + device + ".csv";
    const CliRun run = runCli({"solve", "--scene", "builtin", "--size", "128x128", device, "--out", csv});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("converged"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("iterations: mean"), std::string::npos) << run.out;
    std::ifstream file(csv);
    std::string line;
    ASSERT_TRUE(std::getline(file, line));
    EXPECT_EQ(line, "mesh,vertex,x,y,z,px,py,pz,path_length,iterations,status");
    std::vector<std::string> statuses;
    while (std::getline(file, line)) statuses.push_back(line.substr(line.rfind(',') + 1));
    EXPECT_GT(statuses.size(), 10000u) << "every vertex of the built-in scene";
    size_t converged = 0;
    for (const std::string& status : statuses) {
      EXPECT_TRUE(status == "converged" || status == "max_iterations" || status == "no_reflection" ||
                  status == "inside" || status == "invalid_input" || status == "unstable")
          << status;
      converged += status == "converged";
    }
    EXPECT_GT(converged, statuses.size() / 2);
    tables.push_back(statuses);
  }
  ASSERT_EQ(tables[0].size(), tables[1].size());
  size_t same = 0;
  for (size_t i = 0; i < tables[0].size(); ++i) same += tables[0][i] == tables[1][i];
  EXPECT_GT(double(same) / double(tables[0].size()), 0.99) << "GPU and CPU twin agree on statuses";

  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"solve", "--max-iterations", "0", "--out", folder + "/x.csv"},
        std::vector<std::string>{"solve", "--tolerance", "-1", "--out", folder + "/x.csv"},
        std::vector<std::string>{"solve", "--solver", "newton", "--out", folder + "/x.csv"},
        std::vector<std::string>{"solve", "--scene", "builtin"}}) {
    const CliRun run = runCli(bad);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  }
  EXPECT_FALSE(fs::exists(folder + "/x.csv"));
}

TEST(SpecularCli, CompareReportsMetricsAsTextAndJson) {
  const std::string folder = freshTestFolder("compare");
  image::ImageRGBA a(8, 8, glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  image::ImageRGBA b = a;
  b.at(3, 4) = glm::vec4(1.0f);
  image::writeExr(folder + "/a.exr", a);
  image::writeExr(folder + "/b.exr", b);
  const CliRun text = runCli({"compare", folder + "/a.exr", folder + "/b.exr", "--out-diff", folder + "/d.png"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("PSNR"), std::string::npos) << text.out;
  EXPECT_TRUE(fs::exists(folder + "/d.png"));
  const CliRun json = runCli({"compare", folder + "/a.exr", folder + "/b.exr", "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const nlohmann::json result = nlohmann::json::parse(json.out);
  EXPECT_EQ(result["pixelCount"].get<uint64_t>(), 64u);
  EXPECT_EQ(result["pixelsOverThreshold"].get<uint64_t>(), 1u);

  image::writeExr(folder + "/small.exr", image::ImageRGBA(4, 4));
  const CliRun mismatch = runCli({"compare", folder + "/a.exr", folder + "/small.exr"});
  EXPECT_EQ(mismatch.exitCode, 1);
  EXPECT_EQ(lineCount(mismatch.err), 1u) << mismatch.err;
  const CliRun missing = runCli({"compare", folder + "/a.exr", folder + "/nope.exr"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("nope.exr"), std::string::npos);
}

}  // namespace
}  // namespace spec::testing

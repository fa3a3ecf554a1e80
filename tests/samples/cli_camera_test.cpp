// The camera `specular` renders with: its near and far planes follow the view
// the options ask for (every method, the Embree reference included), and a
// faulty scene camera is blamed on the scene, not on the options.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/image/exr_io.h"
#include "engine/scene/gltf_writer.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "tests/samples/cli_checks.h"
#include "tests/samples/cli_runner.h"

namespace spec::testing {
namespace {

// A 20 x 20 floor with a mirror ball of radius 1 on it, lit, without a camera:
// the tool frames it from about 37 units away.
scene::Scene ballOnFloor() {
  scene::Scene scene;
  const uint32_t grey = scene::addMaterial(scene, "grey", glm::vec3(0.6f), 0.0f, 0.8f);
  const uint32_t mirror = scene::addMaterial(scene, "mirror", glm::vec3(0.95f), 1.0f, 0.0f);
  scene::addMeshInstance(scene, "floor", scene::makePlane(20.0f, 8), grey, glm::mat4(1.0f));
  scene::addMeshInstance(scene, "ball", scene::makeUvSphere(1.0f, 48, 24), mirror,
                         scene::translation({0.0f, 1.0f, 0.0f}))
      .reflector = scene::Reflector{scene::ReflectorShape::Sphere, std::nullopt};
  scene::Light light;
  light.name = "lamp";
  light.position = {2.0f, 6.0f, 3.0f};
  light.intensity = 60.0f;
  scene.lights.push_back(light);
  return scene;
}

double coverage(const image::ImageRGBA& picture) {
  double covered = 0;
  for (const glm::vec4& p : picture.pixels) covered += p.a > 0.0f;
  return covered / double(picture.pixels.size());
}

// From 4.5 units the ball fills the middle of the view and the floor the lower
// half; the framing camera's near plane (about 11 units) would leave only a
// strip of distant floor. From 110 units the framing camera's far plane
// (about 100) would clip everything.
TEST(SpecularCliCamera, EyeOptionsRefitNearAndFarForRasterAndReference) {
  const std::string folder = freshTestFolder("camera-near-far");
  const std::string scenePath = folder + "/ball.gltf";
  scene::writeGltf(ballOnFloor(), scenePath, scene::GltfContainer::EmbeddedBuffer);
  struct View {
    std::string eye;
    double minCoverage;
  };
  for (const View& view : {View{"0,1.5,4.5", 0.55}, View{"0,20,110", 0.003}}) {
    std::vector<double> covered;
    for (const char* method : {"none", "embree"}) {
      const std::string out = folder + "/" + method + ".exr";
      const CliRun run = runCli({"render", "--scene", scenePath, "--size", "64x64", "--method", method, "--bounces",
                                 "0", "--eye", view.eye, "--target", "0,1,0", "--out", out});
      ASSERT_EQ(run.exitCode, 0) << run.err;
      const image::ImageRGBA picture = image::readExr(out);
      if (view.eye == "0,1.5,4.5") {
        EXPECT_GT(picture.at(32, 32).a, 0.0f) << method << ": the ball is in the middle";
      }
      covered.push_back(coverage(picture));
      EXPECT_GT(covered.back(), view.minCoverage) << method << " from " << view.eye;
    }
    EXPECT_NEAR(covered[0], covered[1], 0.01) << "raster and reference clip alike from " << view.eye;
  }
}

// The built-in scene's own camera has its far plane at 30 units; moved 45
// units out by --eye, it must still see the room.
TEST(SpecularCliCamera, EyeOptionsRefitASceneCamerasPlanes) {
  const std::string folder = freshTestFolder("camera-scene-camera");
  std::vector<double> covered;
  for (const char* method : {"none", "embree"}) {
    const std::string out = folder + "/" + method + ".exr";
    const CliRun run = runCli({"render", "--size", "48x48", "--method", method, "--bounces", "0", "--eye", "0,5,45",
                               "--target", "0,1,0", "--out", out});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    covered.push_back(coverage(image::readExr(out)));
    EXPECT_GT(covered.back(), 0.02) << method << ": the far plane of 30 units would leave nothing";
  }
  EXPECT_NEAR(covered[0], covered[1], 0.01);
}

// The glTF loader keeps a camera at 3e38 (finite), but its target, one unit
// ahead, is the same float: the scene is at fault, not --eye/--target.
TEST(SpecularCliCamera, AFaultySceneCameraIsBlamedOnTheScene) {
  const std::string folder = freshTestFolder("camera-faulty");
  scene::Scene scene = ballOnFloor();
  scene::Camera far;
  far.name = "faraway";
  scene.cameras.push_back(far);
  const std::string scenePath = folder + "/far.gltf";
  scene::writeGltf(scene, scenePath, scene::GltfContainer::EmbeddedBuffer);
  // The camera node moved to z = 3e38, looking down -Z as glTF cameras do.
  nlohmann::json gltf = nlohmann::json::parse(std::ifstream(scenePath));
  for (nlohmann::json& node : gltf["nodes"])
    if (node.contains("camera")) node["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3e38, 1};
  std::ofstream(scenePath) << gltf.dump();
  const CliRun run = runCli({"render", "--scene", scenePath, "--size", "16x16", "--out", folder + "/x.png"});
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(lineCount(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find(scenePath + ": camera 'faraway'"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("--eye"), std::string::npos) << run.err;
  // Given a sound --eye/--target, the same camera's field of view still serves.
  const CliRun placed = runCli({"render", "--scene", scenePath, "--size", "16x16", "--method", "none", "--eye",
                                "0,2,6", "--target", "0,1,0", "--out", folder + "/x.png"});
  EXPECT_EQ(placed.exitCode, 0) << placed.err;
  EXPECT_TRUE(std::filesystem::exists(folder + "/x.png"));
}

}  // namespace
}  // namespace spec::testing

// The reflection passes on lavapipe, with validation: the cube capture's
// orientation, the on-screen test's promise, the CPU solver refused by name,
// dropping unconverged triangles, the parallax variant and bad options.
#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/image_transfer.h"
#include "engine/image/compare.h"
#include "engine/render/gpu_scene.h"
#include "engine/scene/procedural.h"
#include "samples/host/cube_capture.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/passes/tolerances.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::passes_test {
namespace {

using namespace spec::reflection;

class PassesGpuTest : public spec::testing::GpuTest {
 protected:
  ReflectionFrame render(const TestScene& t, ReflectionMethod method, uint32_t size = 96,
                         SolverOptions solver = {}, EnvMapOptions envMap = {}) {
    ReflectionRenderOptions options;
    options.width = options.height = size;
    options.method = method;
    options.solver = solver;
    options.envMap = envMap;
    options.reflectors = t.reflectors;
    return renderWithReflections(ctx(), commandPool(), t.scene, t.camera, options);
  }
};

// An emissive marker in direction (1, 0.3, -0.4) from the probe must land on
// the +X face at s = (0.4 + 1) / 2, t = (-0.3 + 1) / 2 (Vulkan's cube table).
TEST_F(PassesGpuTest, CubeCaptureFollowsVulkanFaceLayout) {
  scene::Scene s;
  s.meshes.push_back(scene::makeBox(glm::vec3(0.08f)));
  scene::Material glow;
  glow.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glow.emissive = glm::vec3(5.0f);
  s.materials.push_back(glow);
  scene::Instance marker;
  marker.transform[3] = glm::vec4(glm::vec3(1.0f, 0.3f, -0.4f) * 2.0f, 1.0f);
  s.instances.push_back(marker);
  render::GpuScene gpuScene = render::uploadScene(ctx(), commandPool(), s);
  const uint32_t size = 64;
  CubeCapture capture = createCubeCapture(ctx(), commandPool(), gpuScene, size);
  gpu::submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    recordCubeCapture(cmd, capture, glm::vec3(0.0f), 0.05f, 20.0f);
  });
  const std::vector<float> face = gpu::readImageRGBA32F(
      ctx(), commandPool(), capture.cube, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0);
  size_t brightest = 0;
  for (size_t i = 0; i < size_t(size) * size; ++i)
    if (face[4 * i] > face[4 * brightest]) brightest = i;
  EXPECT_GT(face[4 * brightest], 1.0f);
  EXPECT_NEAR(float(brightest % size) + 0.5f, 0.7f * size, 2.0f);
  EXPECT_NEAR(float(brightest / size) + 0.5f, 0.35f * size, 2.0f);
  destroyCubeCapture(device(), capture);
  render::destroyGpuScene(device(), gpuScene);
}

TEST_F(PassesGpuTest, OffScreenReflectorCostsNothing) {
  TestScene t = contactScene();
  t.camera.target = t.camera.eye + glm::vec3(-1.0f, -0.3f, 1.0f);  // turned away from the mirror
  const ReflectionFrame exact = render(t, ReflectionMethod::Exact);
  const ReflectionFrame none = render(t, ReflectionMethod::None);
  ASSERT_EQ(exact.solves.size(), 1u);
  EXPECT_FALSE(exact.solves[0].onScreen);
  EXPECT_TRUE(exact.solves[0].results.empty());
  for (const gpu::PassTime& pass : exact.passTimes)
    EXPECT_TRUE(pass.name == "shadow" || pass.name == "forward" || pass.name == "hooks" ||
                pass.name == "readback")
        << pass.name;
  const image::CompareResult difference = image::compareImages(exact.image, none.image);
  EXPECT_EQ(difference.maxError, 0.0);
}

// The exact method reaches the module through its public API, which solves on
// the GPU only (the CPU twin is checked against the compute pass in
// tests/reflection/solver): asking for the CPU twin is refused by name.
TEST_F(PassesGpuTest, CpuSolverIsRefusedByName) {
  const TestScene t = contactScene();
  SolverOptions cpu;
  cpu.device = SolverDevice::Cpu;
  try {
    render(t, ReflectionMethod::Exact, 64, cpu);
    FAIL() << "the CPU solver was accepted";
  } catch (const spec::Error& error) {
    EXPECT_NE(std::string(error.what()).find("--cpu"), std::string::npos) << error.what();
  }
}

// With one iteration and a tiny tolerance nothing converges: the compaction
// must then drop every reflected triangle, leaving the mirror's own shading.
TEST_F(PassesGpuTest, TrianglesWithoutValidReflectionAreNotDrawn) {
  const TestScene t = contactScene();
  SolverOptions starved;
  starved.maxIterations = 1;
  starved.tolerancePx = 1.0e-6f;
  const ReflectionFrame exact = render(t, ReflectionMethod::Exact, 96, starved);
  const ReflectionFrame none = render(t, ReflectionMethod::None, 96);
  ASSERT_EQ(exact.solves.size(), 1u);
  size_t converged = 0;
  for (const gpu_shared::SolverResult& r : exact.solves[0].results)
    converged += r.status == SPEC_SOLVER_CONVERGED;
  // Only the mirror's own vertices (which touch it) converge.
  EXPECT_LE(converged, t.scene.meshes[t.scene.instances[1].mesh].vertices.size());
  const image::CompareResult difference = image::compareImages(exact.image, none.image);
  EXPECT_EQ(difference.maxError, 0.0);
  // And with the default solver the reflection is there.
  const ReflectionFrame solved = render(t, ReflectionMethod::Exact, 96);
  EXPECT_GT(image::compareImages(solved.image, none.image).meanAbsError, 0.001);
}

TEST_F(PassesGpuTest, ParallaxCorrectedEnvMapDiffersOnTheMirror) {
  const TestScene t = contactScene();
  EnvMapOptions plain;
  plain.faceSize = 64;
  EnvMapOptions boxed = plain;
  boxed.parallaxCorrected = true;
  boxed.boxMin = glm::vec3(-6.0f, 0.0f, -6.0f);
  boxed.boxMax = glm::vec3(6.0f, 6.0f, 6.0f);
  const ReflectionFrame a = render(t, ReflectionMethod::EnvMap, 96, {}, plain);
  const ReflectionFrame b = render(t, ReflectionMethod::EnvMap, 96, {}, boxed);
  image::CompareOptions compare;
  compare.mask = &a.reflectorMask;
  const image::CompareResult difference = image::compareImages(a.image, b.image, compare);
  EXPECT_GT(difference.meanAbsError, 0.001);
  EXPECT_EQ(difference.nonFinitePixels, 0u);
  // Off the mirror, nothing changes.
  image::Mask outside = a.reflectorMask;
  for (uint8_t& v : outside.values) v = !v;
  compare.mask = &outside;
  EXPECT_EQ(image::compareImages(a.image, b.image, compare).maxError, 0.0);
}

TEST_F(PassesGpuTest, BadOptionsAreOneLineErrors) {
  const TestScene t = contactScene();
  EnvMapOptions tiny;
  tiny.faceSize = 4;
  try {
    render(t, ReflectionMethod::EnvMap, 32, {}, tiny);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "environment map face size: 4 outside 8..4096");
  }
  SolverOptions bad;
  bad.maxIterations = 0;
  EXPECT_THROW(render(t, ReflectionMethod::Exact, 32, bad), Error);
}

}  // namespace
}  // namespace spec::passes_test

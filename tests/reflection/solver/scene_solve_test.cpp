// solveScene, the entry point of `specular solve`: every vertex of every
// non-reflector instance, in world space, on the CPU and on the GPU.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/solver/scene_solve.h"
#include "tests/reflection/solver/vertex_clouds.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

// A unit-sphere reflector (a cube mesh fitted as a Sphere) and a quad of four
// vertices placed by its instance transform.
scene::Scene mirrorAndQuad() {
  scene::Scene s;
  scene::Mesh box;
  for (int i = 0; i < 8; ++i)
    box.vertices.push_back({glm::vec3(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f)});
  box.indices = {0, 1, 2};
  scene::Mesh quad;
  quad.name = "quad";
  for (glm::vec3 p : {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)})
    quad.vertices.push_back({p});
  quad.indices = {0, 1, 2, 0, 2, 3};
  s.meshes = {box, quad};
  s.materials.resize(1);
  scene::Instance mirror;
  mirror.name = "mirror";
  mirror.mesh = 0;
  mirror.reflector = scene::Reflector{scene::ReflectorShape::Sphere, std::nullopt};
  scene::Instance wall;
  wall.name = "wall";
  wall.mesh = 1;
  wall.transform = glm::mat4(1.0f);
  wall.transform[3] = glm::vec4(0.5f, 0.0f, 2.0f, 1.0f);  // in front of the mirror, towards the eye
  s.instances = {mirror, wall};
  return s;
}

class SceneSolveTest : public GpuTest {};

TEST_F(SceneSolveTest, CpuAndGpuSolveEveryVertexInWorldSpace) {
  const scene::Scene s = mirrorAndQuad();
  reflection::SolverOptions options;
  options.device = reflection::SolverDevice::Cpu;
  const reflection::SceneSolve cpu = reflection::solveScene(s, measurementCamera(), 256, 256, options);
  options.device = reflection::SolverDevice::Gpu;
  const reflection::SceneSolve gpu =
      reflection::solveScene(s, measurementCamera(), 256, 256, options, &ctx(), commandPool());
  ASSERT_EQ(cpu.vertices.size(), 4u);
  ASSERT_EQ(gpu.vertices.size(), 4u);
  EXPECT_EQ(cpu.gpuMilliseconds, 0.0);
  EXPECT_GT(gpu.gpuMilliseconds, 0.0);
  for (uint32_t i = 0; i < 4; ++i) {
    const reflection::VertexReflection& c = cpu.vertices[i];
    EXPECT_EQ(c.reflector, 0u);
    EXPECT_EQ(c.instance, 1u);
    EXPECT_EQ(c.mesh, 1u);
    EXPECT_EQ(c.vertex, i);
    EXPECT_FLOAT_EQ(c.position.z, 2.0f);
    EXPECT_FLOAT_EQ(c.position.x, s.meshes[1].vertices[i].position.x + 0.5f);
    EXPECT_EQ(c.status, reflection::SolverStatus::Converged);
    EXPECT_NEAR(glm::length(c.point), 1.0f, 1e-5f);
    EXPECT_NEAR(c.pathLength, glm::length(c.position - c.point), 1e-5f);
    EXPECT_EQ(gpu.vertices[i].status, c.status);
    EXPECT_LT(glm::length(gpu.vertices[i].point - c.point), 1e-5f);
  }
}

TEST(SceneSolve, RefusesASceneWithoutReflectorAndBadOptions) {
  scene::Scene s = mirrorAndQuad();
  reflection::SolverOptions options;
  options.device = reflection::SolverDevice::Cpu;
  options.maxIterations = 0;
  EXPECT_THROW(reflection::solveScene(s, measurementCamera(), 64, 64, options), spec::Error);
  options.maxIterations = 8;
  s.instances[0].reflector.reset();
  EXPECT_THROW(reflection::solveScene(s, measurementCamera(), 64, 64, options), spec::Error);
  EXPECT_THROW(reflection::parseSolverKind("newton"), spec::Error);
  EXPECT_EQ(reflection::parseSolverKind("rh06"), reflection::SolverKind::Rh06);
}

}  // namespace
}  // namespace spec::testing

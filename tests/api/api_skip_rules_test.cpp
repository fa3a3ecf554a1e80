// The module's skipping rules (SpecularSkipRule): each skips work a frame does
// not need, is seen to skip it (stats, compiled pipelines), and leaves the
// picture as it is with the rule turned off.
#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "reflection/api/api_state.h"
#include "samples/host/reflection_frame.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::testing {
namespace {

using reflection::ReflectionFrame;
using reflection::ReflectionRenderer;

class SkipRulesTest : public GpuTest {
 protected:
  struct Run {
    ReflectionFrame frame;
    SpecularFrameStats stats{};
    uint32_t pipelinesAfterCreate = 0;
    uint32_t pipelinesAfterFrame = 0;
  };

  static uint32_t compiledSolverPipelines(const ReflectionRenderer& r) {
    uint32_t count = 0;
    for (const auto& bySolver : r.exact.context->solverPass.pipelines)
      for (const auto& byReflector : bySolver)
        for (VkPipeline pipeline : byReflector) count += pipeline != VK_NULL_HANDLE;
    return count;
  }

  Run render(const passes_test::TestScene& t, uint32_t disabledRules) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = 128;
    options.reflectors = t.reflectors;
    options.disabledSkipRules = disabledRules;
    ReflectionRenderer r = reflection::createReflectionRenderer(ctx(), commandPool(), t.scene, options);
    Run run;
    run.pipelinesAfterCreate = compiledSolverPipelines(r);
    run.frame = reflection::renderReflectionFrame(ctx(), commandPool(), r, t.camera);
    run.stats = r.exact.lastStats;
    run.pipelinesAfterFrame = compiledSolverPipelines(r);
    reflection::destroyReflectionRenderer(device(), r);
    return run;
  }
};

uint32_t vertexCount(const scene::Scene& s, uint32_t instance) {
  return uint32_t(s.meshes[s.instances[instance].mesh].vertices.size());
}

// The world-vertex number of `instance`'s first vertex (instances in order).
uint32_t firstVertex(const scene::Scene& s, uint32_t instance) {
  uint32_t first = 0;
  for (uint32_t i = 0; i < instance; ++i) first += vertexCount(s, i);
  return first;
}

uint32_t worldVertexCount(const scene::Scene& s) {
  uint32_t n = 0;
  for (uint32_t i = 0; i < s.instances.size(); ++i) n += vertexCount(s, i);
  return n;
}

TEST_F(SkipRulesTest, ReflectorOwnVerticesAreNotSolvedAndThePictureStays) {
  const passes_test::TestScene t = passes_test::contactScene();
  const uint32_t mirror = t.reflectors.at(0).surface.instance;
  const Run on = render(t, 0);
  const Run off = render(t, SPECULAR_SKIP_REFLECTOR_OWN_VERTICES);
  EXPECT_EQ(off.stats.solvedVertices, worldVertexCount(t.scene));
  EXPECT_EQ(on.stats.solvedVertices, worldVertexCount(t.scene) - vertexCount(t.scene, mirror));
  // The skipped vertices read as no reflection in the copy.
  ASSERT_EQ(on.frame.solves.size(), 1u);
  const uint32_t first = firstVertex(t.scene, mirror);
  for (uint32_t v = 0; v < vertexCount(t.scene, mirror); ++v)
    ASSERT_EQ(on.frame.solves[0].results.at(first + v).status, SPEC_SOLVER_NO_REFLECTION) << v;
  // A reflector is never drawn in itself: the same picture to the bit.
  EXPECT_EQ(image::compareImages(on.frame.image, off.frame.image).maxError, 0.0);
}

// A ball straight behind the mirror sphere as the eye sees it, in the cone of
// its shadow: the sphere's cap the eye sees and the cap the ball sees do not
// meet, so nothing of the ball can appear in it. Returns its instance.
uint32_t addHiddenBall(passes_test::TestScene& t) {
  const uint32_t mirror = t.reflectors.at(0).surface.instance;
  const glm::vec3 center(t.scene.instances[mirror].transform[3]);
  const glm::vec3 behind = center - 2.5f * glm::normalize(t.camera.eye - center);
  const uint32_t hidden = uint32_t(t.scene.instances.size());
  scene::addMeshInstance(t.scene, "hidden ball", scene::makeUvSphere(0.2f, 24, 12),
                         scene::addMaterial(t.scene, {0.2f, 0.8f, 0.2f}, 0.0f, 0.5f), scene::translation(behind));
  return hidden;
}

TEST_F(SkipRulesTest, InstancesASphereCannotShowAreNeitherSolvedNorDrawn) {
  passes_test::TestScene t = passes_test::contactScene();
  const uint32_t mirror = t.reflectors.at(0).surface.instance;
  const uint32_t hidden = addHiddenBall(t);
  const Run on = render(t, 0);
  const Run off = render(t, SPECULAR_SKIP_HIDDEN_INSTANCES);
  const uint32_t solvable = worldVertexCount(t.scene) - vertexCount(t.scene, mirror);
  EXPECT_EQ(off.stats.solvedVertices, solvable);
  EXPECT_EQ(on.stats.solvedVertices, solvable - vertexCount(t.scene, hidden));
  // With the rule off the ball's vertices are solved and find no reflection.
  const uint32_t first = firstVertex(t.scene, hidden);
  for (uint32_t v = 0; v < vertexCount(t.scene, hidden); ++v)
    ASSERT_NE(off.frame.solves.at(0).results.at(first + v).status, SPEC_SOLVER_CONVERGED) << v;
  EXPECT_EQ(image::compareImages(on.frame.image, off.frame.image).maxError, 0.0);
}

// The hidden ball solved (the instance rule off in both runs): in the mirror
// sphere's shadow as the eye sees it, its vertices end no_reflection before
// the first iteration, and no vertex of the scene changes status.
TEST_F(SkipRulesTest, VerticesInTheShadowLeaveBeforeIteratingAndThePictureStays) {
  passes_test::TestScene t = passes_test::contactScene();
  const uint32_t hidden = addHiddenBall(t);
  const Run on = render(t, SPECULAR_SKIP_HIDDEN_INSTANCES);
  const Run off = render(t, SPECULAR_SKIP_HIDDEN_INSTANCES | SPECULAR_SKIP_NO_REFLECTION_EARLY);
  ASSERT_EQ(on.frame.solves.size(), 1u);
  ASSERT_EQ(off.frame.solves.size(), 1u);
  const auto& resultsOn = on.frame.solves[0].results;
  const auto& resultsOff = off.frame.solves[0].results;
  ASSERT_EQ(resultsOn.size(), resultsOff.size());
  uint64_t iterationsOn = 0, iterationsOff = 0;
  for (size_t v = 0; v < resultsOn.size(); ++v) {
    ASSERT_EQ(resultsOn[v].status, resultsOff[v].status) << v;
    iterationsOn += resultsOn[v].iterations;
    iterationsOff += resultsOff[v].iterations;
  }
  const uint32_t first = firstVertex(t.scene, hidden);
  uint64_t ballIterationsOff = 0;
  for (uint32_t v = first; v < first + vertexCount(t.scene, hidden); ++v) {
    ASSERT_EQ(resultsOn.at(v).status, SPEC_SOLVER_NO_REFLECTION) << v;
    ASSERT_EQ(resultsOn.at(v).iterations, 0u) << v;
    ballIterationsOff += resultsOff.at(v).iterations;
  }
  EXPECT_GE(ballIterationsOff, vertexCount(t.scene, hidden));  // iterating takes at least one each
  EXPECT_LE(iterationsOn + ballIterationsOff, iterationsOff);
  EXPECT_EQ(image::compareImages(on.frame.image, off.frame.image).maxError, 0.0);
}

TEST_F(SkipRulesTest, OnlyTheSolverPipelineAFrameUsesIsCompiled) {
  const passes_test::TestScene t = passes_test::contactScene();
  const Run lazy = render(t, 0);
  const Run eager = render(t, SPECULAR_SKIP_UNUSED_SOLVER_PIPELINES);
  EXPECT_EQ(lazy.pipelinesAfterCreate, 0u);
  EXPECT_EQ(lazy.pipelinesAfterFrame, 1u);  // robust, sphere, outside
  EXPECT_EQ(eager.pipelinesAfterCreate, 12u);
  EXPECT_EQ(image::compareImages(lazy.frame.image, eager.frame.image).maxError, 0.0);
}

}  // namespace
}  // namespace spec::testing

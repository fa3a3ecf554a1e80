// The demo scene without a device: frame K's pose is a pure function of K,
// the moving objects move and stay out of the kettle, and the rolling ball
// touches the kettle body once a period.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "engine/scene/scene_stats.h"
#include "reflection/shape/reflector_surface.h"
#include "samples/demo/demo_scene.h"

namespace spec::demo {
namespace {

void expectSamePose(const scene::Scene& a, const scene::Scene& b) {
  ASSERT_EQ(a.instances.size(), b.instances.size());
  for (size_t i = 0; i < a.instances.size(); ++i)
    EXPECT_EQ(a.instances[i].transform, b.instances[i].transform) << a.instances[i].name;
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (size_t i = 0; i < a.lights.size(); ++i) EXPECT_EQ(a.lights[i].position, b.lights[i].position);
  EXPECT_EQ(a.cameras.at(0).eye, b.cameras.at(0).eye);
  EXPECT_EQ(a.cameras.at(0).target, b.cameras.at(0).target);
}

TEST(DemoScene, FrameKIsAPureFunctionOfK) {
  DemoScene walked = makeDemoScene();
  for (uint32_t k = 0; k <= 90; ++k) poseDemoScene(walked, k);
  DemoScene jumped = makeDemoScene();
  poseDemoScene(jumped, 1234);
  poseDemoScene(jumped, 90);
  expectSamePose(walked.scene, jumped.scene);
}

TEST(DemoScene, HasTheReflectorsTexturesAndMoversTheIssueAsksFor) {
  const DemoScene demo = makeDemoScene();
  const std::vector<reflection::ReflectorSurface> reflectors = reflection::findReflectors(demo.scene);
  ASSERT_EQ(reflectors.size(), 3u);
  EXPECT_EQ(reflectors[0].instance, demo.rig.kettleBody);
  EXPECT_EQ(reflectors[0].shape, scene::ReflectorShape::Mesh);
  EXPECT_EQ(reflectors[1].instance, demo.rig.chromeSphere);
  EXPECT_EQ(reflectors[1].shape, scene::ReflectorShape::Sphere);
  EXPECT_EQ(reflectors[2].instance, demo.rig.concaveMirror);
  const std::vector<reflection::ReflectorSetup> setups = demoReflectorSetups(demo);
  ASSERT_EQ(setups.size(), 3u);
  EXPECT_EQ(setups[0].model.evaluation, reflection::ReflectorEvaluation::CubeMap);
  EXPECT_EQ(setups[2].model.side, reflection::MirrorSide::Inside);
  EXPECT_NE(setups[2].model.clip, glm::vec4(0.0f)) << "the concave mirror is open: it needs its clip plane";
  EXPECT_GE(demo.scene.textures.size(), 3u);
  EXPECT_EQ(demo.rig.figure.size(), 6u);
}

TEST(DemoScene, MoversLightAndCameraMoveBetweenFrames) {
  DemoScene a = makeDemoScene(), b = makeDemoScene();
  poseDemoScene(b, 1);
  for (uint32_t i : {a.rig.rollingBall, a.rig.circlingCube, a.rig.figure[0]})
    EXPECT_NE(a.scene.instances[i].transform, b.scene.instances[i].transform) << a.scene.instances[i].name;
  EXPECT_NE(a.scene.lights[a.rig.movingLight].position, b.scene.lights[b.rig.movingLight].position);
  EXPECT_NE(a.scene.cameras[0].eye, b.scene.cameras[0].eye);
  EXPECT_EQ(a.scene.instances[a.rig.kettleBody].transform, b.scene.instances[b.rig.kettleBody].transform);
}

// The ball's distance to the kettle body's vertices: never inside it (less
// than its radius, within the tessellation's chords) and, once a period,
// touching it at the body's widest point.
TEST(DemoScene, TheRollingBallTouchesTheKettleWithoutEnteringIt) {
  DemoScene demo = makeDemoScene();
  const scene::Instance& body = demo.scene.instances[demo.rig.kettleBody];
  const scene::Mesh& mesh = demo.scene.meshes[body.mesh];
  const scene::Mesh& ballMesh = demo.scene.meshes[demo.scene.instances[demo.rig.rollingBall].mesh];
  const float radius = glm::length(ballMesh.vertices[0].position);
  float closestEver = 1e9f;
  for (uint32_t k = 0; k < demoBallPeriodFrames(); k += 3) {
    poseDemoScene(demo, k);
    const glm::vec3 center(demo.scene.instances[demo.rig.rollingBall].transform[3]);
    float closest = 1e9f;
    for (const scene::Vertex& v : mesh.vertices)
      closest = std::min(closest, glm::distance(glm::vec3(body.transform * glm::vec4(v.position, 1.0f)), center));
    EXPECT_GE(closest, radius * (1.0f - 1e-4f)) << "frame " << k;
    closestEver = std::min(closestEver, closest);
  }
  EXPECT_LE(closestEver, radius * (1.0f + 1e-4f)) << "the ball never touches the kettle";
  poseDemoScene(demo, 0);
  EXPECT_LE(glm::distance(glm::vec3(demo.scene.instances[demo.rig.rollingBall].transform[3]), demoKettleContactPoint()),
            radius * 1.0001f);
}

}  // namespace
}  // namespace spec::demo

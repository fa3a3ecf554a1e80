// The forward pass skips instances outside the view frustum
// (RendererOptions::cullOutsideView): fewer draws, the same picture.
#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/render/forward_pass.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/camera.h"
#include "engine/scene/procedural.h"
#include "engine/scene/scene_builder.h"
#include "tests/support/gpu_test.h"

namespace spec::render {
namespace {

TEST(ForwardCulling, BoxesOutsideOnePlaneAreRejected) {
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 5.0f);
  camera.target = glm::vec3(0.0f);
  const glm::mat4 viewProjection = scene::projectionMatrix(camera, 1.0f) * scene::viewMatrix(camera);
  EXPECT_TRUE(boxMayBeVisible(viewProjection, {glm::vec3(-0.5f), glm::vec3(0.5f)}));
  EXPECT_FALSE(boxMayBeVisible(viewProjection, {glm::vec3(-0.5f, -0.5f, 6.0f), glm::vec3(0.5f, 0.5f, 7.0f)}));  // behind
  EXPECT_FALSE(boxMayBeVisible(viewProjection, {glm::vec3(20.0f, -0.5f, -0.5f), glm::vec3(21.0f, 0.5f, 0.5f)}));  // beside
  // Straddling the edge of the view: kept.
  EXPECT_TRUE(boxMayBeVisible(viewProjection, {glm::vec3(1.5f, -0.5f, -0.5f), glm::vec3(4.0f, 0.5f, 0.5f)}));
  EXPECT_FALSE(boxMayBeVisible(viewProjection, {glm::vec3(1.0f), glm::vec3(-1.0f)}));  // empty
}

class ForwardCullingTest : public testing::GpuTest {};

TEST_F(ForwardCullingTest, InstancesOutsideTheViewAreNotDrawnAndThePictureStays) {
  scene::Scene scene = scene::makeMirrorSphereScene();
  const scene::Camera camera = scene.cameras.at(0);
  const uint32_t material = scene::addMaterial(scene, {0.2f, 0.7f, 0.2f}, 0.0f, 0.5f);
  const uint32_t box = scene::addMesh(scene, scene::makeBox(glm::vec3(0.3f)), "outside box");
  scene::addInstance(scene, "behind the eye", box, material, scene::translation(camera.eye + glm::vec3(0, 0, 3)));
  scene::addInstance(scene, "far beside", box, material, scene::translation(glm::vec3(40.0f, 1.0f, 0.0f)));
  GpuScene gpuScene = uploadScene(ctx(), commandPool(), scene);
  RenderedFrame frames[2];
  uint32_t draws[2] = {};
  for (int cull = 0; cull < 2; ++cull) {
    RendererOptions options;
    options.cullOutsideView = cull == 1;
    Renderer renderer = createRenderer(ctx(), commandPool(), gpuScene, 96, 96, options);
    frames[cull] = renderToImage(ctx(), commandPool(), renderer, camera);
    draws[cull] = renderer.forwardDraws;
    destroyRenderer(device(), renderer);
  }
  EXPECT_EQ(draws[0], uint32_t(scene.instances.size()));
  EXPECT_EQ(draws[1], uint32_t(scene.instances.size()) - 2);
  EXPECT_EQ(image::compareImages(frames[0].image, frames[1].image).maxError, 0.0);
  EXPECT_EQ(frames[0].instanceIds, frames[1].instanceIds);
  destroyGpuScene(device(), gpuScene);
}

}  // namespace
}  // namespace spec::render

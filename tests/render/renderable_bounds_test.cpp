// Scenes at the edges of float32 (hardening issue, item 8): coordinates that
// overflow the shadow frusta, or a scene so far from the origin that float
// cannot resolve it, are one clear error at upload instead of an all-black
// image; a scene moved as far as the bound allows renders as it does at the
// origin, its shadows included.
#include <cstdio>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/render/gpu_scene.h"
#include "engine/lighting/shadow_frusta.h"
#include "engine/scene/light_data.h"
#include "tests/render/render_fixture.h"

namespace spec::render::testing {
namespace {

using namespace spec::lighting;

class RenderableBoundsTest : public RenderTest {};

// A plane and a box casting a shadow on it under a directional light, and a
// camera looking down at them: a scene about 8 units across.
scene::Scene shadowedScene() {
  scene::Scene s = planeScene(6.0f, glm::vec3(0.7f));
  addBox(s, {-0.5f, 1.0f, 0.3f}, {0.5f, 0.1f, 0.5f}, glm::vec3(0.5f));
  s.lights.push_back(directionalLight({0.5f, -1.0f, 0.2f}, 2.0f));
  return s;
}

void translate(scene::Scene& s, scene::Camera& camera, glm::vec3 offset) {
  for (scene::Instance& instance : s.instances)
    instance.transform = glm::translate(glm::mat4(1.0f), offset) * instance.transform;
  for (scene::Light& light : s.lights) light.position += offset;
  camera.eye += offset;
  camera.target += offset;
}

std::string uploadError(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& s) {
  GpuScene gpuScene = uploadScene(ctx, pool, s);
  std::string message;
  try {
    Renderer renderer = createRenderer(ctx, pool, gpuScene, kSize, kSize, {});
    destroyRenderer(ctx.device, renderer);
  } catch (const Error& error) {
    message = error.what();
  }
  destroyGpuScene(ctx.device, gpuScene);
  return message;
}

TEST(RenderableBounds, CoordinatesBeyondFloatRangeAreAnErrorNamingThem) {
  try {
    checkRenderableBounds(glm::vec3(-1.0f), glm::vec3(3.4e38f, 1.0f, 1.0f));
    FAIL() << "expected spec::Error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "scene bounds: coordinates up to 3.4e+38 exceed what float32 can render (|x| <= 1e+18)");
  }
  EXPECT_THROW(checkRenderableBounds(glm::vec3(1e38f), glm::vec3(1e38f + 1e32f)), Error);
}

TEST(RenderableBounds, SceneTooFarFromTheOriginForItsSizeIsAnError) {
  // 8 units at 1e7: float resolves 1.2 there (measured before: black image).
  try {
    checkRenderableBounds(glm::vec3(1e7f), glm::vec3(1e7f) + glm::vec3(6.0f, 2.0f, 5.0f));
    FAIL() << "expected spec::Error";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find("scene bounds: at 1e+07 from the origin float32 resolves 1.19"), 0u) << message;
    EXPECT_NE(message.find("of the scene's size 8.06"), std::string::npos) << message;
  }
  // The same scene at 1e5 (float resolves 0.012 there), or 1e7 when it is
  // 1e4 across, is fine.
  EXPECT_NO_THROW(checkRenderableBounds(glm::vec3(1e5f), glm::vec3(1e5f) + glm::vec3(6.0f, 2.0f, 5.0f)));
  EXPECT_NO_THROW(checkRenderableBounds(glm::vec3(1e7f), glm::vec3(1e7f + 1e4f)));
  EXPECT_NO_THROW(checkRenderableBounds(glm::vec3(0.0f), glm::vec3(0.0f)));  // a point: nothing to resolve
}

TEST(RenderableBounds, ShadowFrustaHoldEveryCornerInFloatFarFromTheOrigin) {
  // Inside the bound the float fit holds: the GPU applies the layer matrix in
  // float, and its rounding must not push a corner of the bounds out of the
  // layer's depth range (a clipped caster casts no shadow).
  const glm::vec3 offset(1e5f, -6e4f, 8e4f);
  const glm::vec3 lo = offset + glm::vec3(-3.0f, 0.0f, -3.0f), hi = offset + glm::vec3(3.0f, 1.1f, 3.0f);
  const std::vector<gpu_shared::LightData> lights = {
      scene::toLightData(directionalLight({0.5f, -1.0f, 0.2f}, 1.0f)),
      scene::toLightData(pointLight(offset + glm::vec3(1.0f, 3.0f, -1.0f), 1.0f))};
  const ShadowPlan plan = planShadows(lights, lo, hi, {});
  for (size_t layer = 0; layer < plan.layers.size(); ++layer) {
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
      const glm::vec4 clip = plan.layers[layer] * glm::vec4(corner, 1.0f);
      if (clip.w <= 0.0f || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) continue;  // another face's
      EXPECT_GE(clip.z, 0.0f) << "layer " << layer << " corner " << i;
      EXPECT_LE(clip.z, clip.w) << "layer " << layer << " corner " << i;
    }
  }
}

TEST_F(RenderableBoundsTest, HugeVertexOrNodeIsAnErrorAtUploadNotABlackImage) {
  scene::Scene vertex = shadowedScene();
  vertex.meshes[vertex.instances[1].mesh].vertices[0].position = glm::vec3(3.4e38f, 0.0f, 0.0f);
  EXPECT_EQ(uploadError(ctx(), commandPool(), vertex).rfind("scene bounds: coordinates up to 3.4e+38", 0), 0u);
  scene::Scene node = shadowedScene();
  node.instances[1].transform = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1e38f, 0.0f));
  EXPECT_EQ(uploadError(ctx(), commandPool(), node).rfind("scene bounds: coordinates up to 1e+38", 0), 0u);
  scene::Scene far = shadowedScene();
  scene::Camera camera = topCamera(5.0f);
  translate(far, camera, glm::vec3(1e7f, 0.0f, 0.0f));
  EXPECT_EQ(uploadError(ctx(), commandPool(), far).rfind("scene bounds: at 1e+07 from the origin", 0), 0u);
  scene::Scene nearer = shadowedScene();
  translate(nearer, camera, glm::vec3(0.0f, 0.0f, -2e5f));
  EXPECT_EQ(uploadError(ctx(), commandPool(), nearer).rfind("scene bounds: at 2e+05 from the origin", 0), 0u);
}

TEST_F(RenderableBoundsTest, SceneMovedToTheBoundRendersAsAtTheOrigin) {
  const scene::Scene atOrigin = shadowedScene();
  const scene::Camera originCamera = topCamera(5.0f);
  const RenderedFrame expected = render(atOrigin, originCamera);
  // At 1e5 float resolves 0.012, 1/720 of the scene's 8.6 units: inside the
  // bound (measured along this direction: acne from 1.5e5, 238 shadowed
  // pixels for 66; black at 1e7).
  scene::Scene moved = shadowedScene();
  scene::Camera movedCamera = originCamera;
  translate(moved, movedCamera, glm::vec3(1e5f, -6e4f, 8e4f));
  const RenderedFrame actual = render(moved, movedCamera);
  size_t shadowedExpected = 0, shadowedActual = 0, differing = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const glm::vec3 a(actual.image.at(x, y)), e(expected.image.at(x, y));
      shadowedExpected += e.x < 0.05f && expected.instanceIds[y * kSize + x] == 1;
      shadowedActual += a.x < 0.05f && actual.instanceIds[y * kSize + x] == 1;
      differing += glm::length(a - e) > 0.05f * glm::length(e) + 1e-3f;
    }
  }
  std::printf("shadowed pixels %zu at the origin, %zu moved; %zu pixels differ\n", shadowedExpected,
              shadowedActual, differing);
  EXPECT_GT(shadowedExpected, 50u);
  EXPECT_NEAR(double(shadowedActual), double(shadowedExpected), 0.1 * double(shadowedExpected));
  // Vertices snap to 0.012 (a tenth of a pixel here): edges may move a pixel.
  EXPECT_LT(differing, size_t(kSize) * kSize / 20) << differing << " pixels differ";
  writeTestImageOnFailure("moved", actual.image);
  writeTestImageOnFailure("origin", expected.image);
}

}  // namespace
}  // namespace spec::render::testing

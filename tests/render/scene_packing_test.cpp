// The CPU side of the renderer: scene checks and packing, closed-mesh
// detection, shadow frusta and the per-frame constants. No device needed.
#include <utility>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/render/renderer.h"
#include "engine/render/scene_packing.h"
#include "engine/lighting/shadow_frusta.h"
#include "engine/scene/light_data.h"
#include "engine/scene/procedural.h"
#include "tests/render/render_fixture.h"
#include "tests/support/exporter_meshes.h"

namespace spec::render::testing {
namespace {

using namespace spec::lighting;

std::string errorOf(const scene::Scene& scene) {
  try {
    packScene(scene);
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}

TEST(ScenePacking, BadIndicesAreErrorsNamingTheElement) {
  scene::Scene scene = planeScene(1.0f, glm::vec3(0.5f));
  scene.instances[0].mesh = 3;
  EXPECT_EQ(errorOf(scene), "instance 0 'plane': mesh 3 out of range (1 meshes)");
  scene.instances[0].mesh = 0;
  scene.instances[0].material = 2;
  EXPECT_EQ(errorOf(scene), "instance 0 'plane': material 2 out of range (1 materials)");
  scene.instances[0].material = 0;
  scene.materials[0].baseColorTexture = 0;
  EXPECT_EQ(errorOf(scene), "material 0: base colour texture 0 out of range (0 textures)");
  scene.materials[0].baseColorTexture = -1;
  scene.meshes[0].indices[4] = 999;
  EXPECT_EQ(errorOf(scene), "mesh 0 'plane': index 4 = 999 out of range (25 vertices)");
}

TEST(ScenePacking, NonFiniteAndNonsenseValuesAreErrors) {
  scene::Scene scene = planeScene(1.0f, glm::vec3(0.5f));
  scene.meshes[0].vertices[2].position.x = std::nanf("");
  EXPECT_EQ(errorOf(scene), "mesh 0 'plane': vertex 2 is not finite");
  scene = planeScene(1.0f, glm::vec3(0.5f));
  scene.materials[0].roughness = 2.0f;
  EXPECT_EQ(errorOf(scene), "material 0: roughness 2.000000 outside [0, 1]");
  scene = planeScene(1.0f, glm::vec3(0.5f));
  scene.instances[0].transform = glm::mat4(0.0f);
  EXPECT_EQ(errorOf(scene), "instance 0 'plane': transform is singular");
  scene = planeScene(1.0f, glm::vec3(0.5f));
  scene.lights.push_back(spotLight({0, 1, 0}, {0, -1, 0}, 1.0f, 0.6f, 0.5f));
  EXPECT_EQ(errorOf(scene), "light 0: cone angles need 0 <= inner < outer <= pi/2");
  scene.lights[0] = pointLight({0, 1, 0}, -1.0f);
  EXPECT_EQ(errorOf(scene), "light 0: negative intensity");
  scene.lights.clear();
  scene::Texture texture;
  texture.width = 2;
  texture.height = 2;
  texture.rgba8.resize(15);
  scene.textures.push_back(texture);
  EXPECT_EQ(errorOf(scene), "texture 0: 15 bytes for 2x2 RGBA8");
}

TEST(ScenePacking, PacksMeshesIntoSharedStreamsWithGlobalIndices) {
  scene::Scene scene = planeScene(2.0f, glm::vec3(0.5f));
  addBox(scene, {0.0f, 1.0f, 0.0f}, glm::vec3(0.5f), glm::vec3(0.2f));
  const PackedScene packed = packScene(scene);
  ASSERT_EQ(packed.meshes.size(), 2u);
  EXPECT_EQ(packed.meshes[1].firstVertex, 25u);
  EXPECT_EQ(packed.meshes[1].firstIndex, packed.meshes[0].indexCount);
  EXPECT_EQ(packed.positions.size(), 25u + 24u);
  // Box indices are global: its first index points past the plane's vertices.
  EXPECT_GE(packed.indices[packed.meshes[1].firstIndex], 25u);
  EXPECT_EQ(packed.instances[1].firstVertex, 25u);
  EXPECT_EQ(packed.instances[1].vertexCount, 24u);
  EXPECT_EQ(packed.instances[1].material, 1u);
  EXPECT_EQ(packed.boundsMin, glm::vec3(-1.0f, 0.0f, -1.0f));
  EXPECT_EQ(packed.boundsMax, glm::vec3(1.0f, 1.5f, 1.0f));
  EXPECT_FALSE(packed.meshes[0].closed);
  EXPECT_TRUE(packed.meshes[1].closed);
}

TEST(ScenePacking, ClosedMeshDetection) {
  EXPECT_TRUE(isClosedMesh(scene::makeBox(glm::vec3(1.0f))));       // flat faces: welded corners
  EXPECT_TRUE(isClosedMesh(scene::makeUvSphere(1.0f, 12, 8)));      // seam and poles welded
  EXPECT_TRUE(isClosedMesh(scene::makeTorus(1.0f, 0.3f, 12, 8)));
  EXPECT_FALSE(isClosedMesh(scene::makePlane(1.0f, 2)));
  scene::Mesh box = scene::makeBox(glm::vec3(1.0f));
  box.indices.resize(box.indices.size() - 3);  // one triangle missing
  EXPECT_FALSE(isClosedMesh(box));
}

TEST(ScenePacking, ZeroAreaPoleTrianglesKeepASphereClosed) {
  // An exported UV sphere's pole rows: two corners on the pole, no area.
  EXPECT_TRUE(isClosedMesh(spec::testing::exporterUvSphere(1.0f, 16, 8)));
}

TEST(ScenePacking, AnInsideOutClosedMeshCountsAsOpen) {
  // Clockwise front faces: back-face culling would hide the visible side.
  scene::Mesh box = scene::makeBox(glm::vec3(1.0f));
  for (size_t t = 0; t + 2 < box.indices.size(); t += 3) std::swap(box.indices[t + 1], box.indices[t + 2]);
  EXPECT_FALSE(isClosedMesh(box));
}

TEST(ShadowFrusta, LayersPerLightType) {
  const std::vector<gpu_shared::LightData> lights = {
      scene::toLightData(directionalLight({0, -1, 0}, 1.0f)),
      scene::toLightData(pointLight({0, 2, 0}, 1.0f)),
      scene::toLightData(spotLight({0, 2, 0}, {0, -1, 0}, 1.0f, 0.2f, 0.5f)),
      scene::toLightData(spotLight({0, 2, 0}, {0, -1, 0}, 1.0f, 0.2f, 1.2f))};
  const ShadowPlan plan = planShadows(lights, glm::vec3(-1.0f), glm::vec3(1.0f), {});
  ASSERT_EQ(plan.lights.size(), 4u);
  EXPECT_EQ(plan.lights[0].layerCount, 1u);
  EXPECT_EQ(plan.lights[1].layerCount, 6u);
  EXPECT_EQ(plan.lights[2].layerCount, 1u);
  EXPECT_EQ(plan.lights[3].layerCount, 6u);
  EXPECT_EQ(plan.lights[3].firstLayer, 8u);
  EXPECT_EQ(plan.layers.size(), 14u);
}

TEST(ShadowFrusta, DirectionalBoxHoldsEverySceneCorner) {
  const glm::vec3 lo(-2.0f, 0.0f, -1.0f), hi(3.0f, 1.0f, 2.0f);
  const auto light = scene::toLightData(directionalLight({0.4f, -1.0f, 0.3f}, 1.0f));
  const ShadowPlan plan = planShadows({light}, lo, hi, {});
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const glm::vec4 clip = plan.layers[0] * glm::vec4(corner, 1.0f);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
    EXPECT_GE(clip.z / clip.w, 0.0f);
    EXPECT_LE(clip.z / clip.w, 1.0f);
  }
}

TEST(ShadowFrusta, CubeFaceOfADirectionHoldsIt) {
  const auto light = scene::toLightData(pointLight({0.5f, 1.0f, -0.5f}, 1.0f));
  const ShadowPlan plan = planShadows({light}, glm::vec3(-3.0f), glm::vec3(3.0f), {});
  const glm::vec3 directions[6] = {{1, 0.3f, -0.2f}, {-1, 0.9f, 0.5f}, {0.2f, 1, -0.9f},
                                   {0.1f, -1, 0.4f}, {-0.5f, 0.5f, 1}, {0.7f, -0.2f, -1}};
  for (int face = 0; face < 6; ++face) {
    const glm::vec4 clip =
        plan.layers[face] * glm::vec4(glm::vec3(light.positionType) + directions[face], 1.0f);
    ASSERT_GT(clip.w, 0.0f) << "face " << face;
    EXPECT_LT(std::abs(clip.x / clip.w), 1.0f) << "face " << face;
    EXPECT_LT(std::abs(clip.y / clip.w), 1.0f) << "face " << face;
  }
}

TEST(ShadowFrusta, BadSettingsAreErrors) {
  ShadowSettings settings;
  settings.resolution = 0;
  EXPECT_THROW(planShadows({}, glm::vec3(0.0f), glm::vec3(1.0f), settings), Error);
}

TEST(FrameConstants, BadCameraIsAnErrorNamingTheCamera) {
  scene::Camera camera = topCamera(3.0f);
  camera.znear = 0.0f;
  camera.name = "cam";
  try {
    frameData(camera, GpuScene{}, {64, 64});
    FAIL() << "expected spec::Error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "camera 'cam': needs 0 < znear < zfar");
  }
}

}  // namespace
}  // namespace spec::render::testing

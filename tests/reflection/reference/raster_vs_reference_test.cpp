// The rasterizer (engine/render on lavapipe, validation on) against the Embree
// reference on scenes without reflectors, where the two must draw the same
// picture: same camera and pixel centres, same shading, and shadows that
// differ only where the filtered shadow map blurs the exact boundary.
//
// Tolerances, from what was measured at 256x256 on lavapipe (each test prints
// its figures). The rasterizer's shadows are 3x3 bilinear PCF over about 4
// shadow texels, the reference's exact, so the strict bound leaves out the
// pixels within kShadowBoundaryRadius of an exact shadow boundary (a change of
// the reference's shadowed-light bits):
// - there, at least 99% of pixels within 2/255 after tone mapping (measured
//   on 2026-12-12: 99.995% built-in default camera, 99.998% overview, 100%
//   sphere scene, 100% textured glTF; largest error 19/255);
// - over all pixels, penumbrae included, at most 5% over 2/255 (measured
//   2.2%, 1.4%, 0.71%, 0.57%);
// - the same instance id at 99.9% of pixels (measured 99.997-100%), which
//   pins the camera convention and the pixel centres.

#include <cstdio>
#include <filesystem>

#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/gltf_loader.h"
#include "engine/scene/gltf_writer.h"
#include "failure_images.h"
#include "reflection/reference/reference_renderer.h"
#include "test_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::reference {
namespace {

constexpr uint32_t kSize = 256;
// The rasterizer's 3x3 bilinear PCF blurs each shadow edge over about 4
// shadow texels, a few pixels here; the reference's are exact. Pixels within
// this many pixels of an exact shadow boundary are left out of the strict bound.
constexpr int kShadowBoundaryRadius = 2;

// `scene` with every reflector turned into a matte, non-reflecting surface of
// the same colour (its own material, so nothing else changes).
scene::Scene withoutReflectors(scene::Scene scene) {
  for (scene::Instance& instance : scene.instances) {
    if (!instance.reflector) continue;
    scene::Material matte = scene.materials[instance.material];
    matte.name += " (made diffuse)";
    matte.metallic = 0.0f;
    matte.roughness = 1.0f;
    instance.material = uint32_t(scene.materials.size());
    scene.materials.push_back(matte);
    instance.reflector.reset();
  }
  return scene;
}

// A textured floor (an 8x8 sRGB checker magnified and repeated twice, so
// bilinear filtering of decoded texels and repeat wrap both show), a box, a
// sphere and a point and a directional light, written as a .glb.
scene::Scene texturedScene() {
  scene::Scene scene;
  scene::Texture checker;
  checker.name = "checker";
  checker.width = checker.height = 8;
  for (uint32_t y = 0; y < 8; ++y) {
    for (uint32_t x = 0; x < 8; ++x) {
      const bool light = (x + y) % 2 == 0;
      checker.rgba8.insert(checker.rgba8.end(), {uint8_t(light ? 230 : 30), uint8_t(light ? 200 : 60),
                                                 uint8_t(16 * x + 8 * y), 255});
    }
  }
  scene.textures.push_back(checker);
  scene::Material floor = test::diffuseMaterial({1.0f, 1.0f, 1.0f});
  floor.baseColorTexture = 0;
  floor.roughness = 0.7f;
  scene::Mesh floorMesh = test::makeQuad(glm::vec3(0.0f), {1, 0, 0}, {0, 0, -1}, 2.0f, 2.0f);
  for (scene::Vertex& v : floorMesh.vertices) v.uv *= 2.0f;
  test::addInstance(scene, floorMesh, floor);
  test::addInstance(scene, test::makeBox({0.3f, 0.4f, 0.3f}), test::diffuseMaterial({0.2f, 0.5f, 0.8f}),
                    glm::translate(glm::mat4(1.0f), {-0.6f, 0.4f, -0.3f}));
  scene::Mesh sphere = test::makeOctahedron(0.35f);
  scene::Material metal = test::mirrorMaterial({0.9f, 0.6f, 0.3f});
  metal.roughness = 0.4f;  // metallic but rough: not a reflector
  test::addInstance(scene, sphere, metal, glm::translate(glm::mat4(1.0f), {0.6f, 0.35f, 0.2f}));
  scene.lights.push_back(test::pointLight({0.5f, 2.0f, 1.0f}, 8.0f));
  scene::Light sun;
  sun.type = scene::LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f));
  sun.intensity = 1.0f;
  scene.lights.push_back(sun);
  scene.cameras.push_back(test::lookAt({0.3f, 1.6f, 2.6f}, {0.0f, 0.2f, 0.0f}, 45.0f));
  return scene;
}

// Pixels farther than `radius` pixels from every exact shadow boundary (a
// change of the reference's shadowed-light bits between two pixels).
image::Mask awayFromShadowBoundaries(const ReferenceResult& reference, int radius) {
  const uint32_t w = reference.image.width, h = reference.image.height;
  image::Mask mask{w, h, std::vector<uint8_t>(size_t(w) * h, 1)};
  auto bits = [&](uint32_t x, uint32_t y) { return reference.shadowedLights[size_t(y) * w + x]; };
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const bool boundary =
          (x + 1 < w && bits(x, y) != bits(x + 1, y)) || (y + 1 < h && bits(x, y) != bits(x, y + 1));
      if (!boundary) continue;
      for (int dy = -radius; dy <= radius + 1; ++dy) {
        for (int dx = -radius; dx <= radius + 1; ++dx) {
          const int64_t px = int64_t(x) + dx, py = int64_t(y) + dy;
          if (px < 0 || py < 0 || px >= int64_t(w) || py >= int64_t(h)) continue;
          mask.at(uint32_t(px), uint32_t(py)) = 0;
        }
      }
    }
  }
  return mask;
}

class RasterVsReference : public testing::GpuTest {
 protected:
  render::RenderedFrame rasterize(const scene::Scene& scene, const scene::Camera& camera) {
    render::GpuScene gpuScene = render::uploadScene(ctx(), commandPool(), scene);
    render::Renderer renderer = render::createRenderer(ctx(), commandPool(), gpuScene, kSize, kSize);
    render::RenderedFrame frame = render::renderToImage(ctx(), commandPool(), renderer, camera);
    render::destroyRenderer(device(), renderer);
    render::destroyGpuScene(device(), gpuScene);
    return frame;
  }

  void expectAgreement(const scene::Scene& scene, const scene::Camera& camera, const std::string& name) {
    const render::RenderedFrame raster = rasterize(scene, camera);
    ReferenceOptions options;
    options.width = options.height = kSize;
    options.progress = false;
    options.instanceIds = true;
    options.shadowedLights = true;
    const ReferenceResult reference = renderReference(scene, camera, options);

    const image::CompareResult all = image::compareImages(raster.image, reference.image);
    const image::Mask mask = awayFromShadowBoundaries(reference, kShadowBoundaryRadius);
    image::CompareOptions maskedOptions;
    maskedOptions.mask = &mask;
    const image::CompareResult away = image::compareImages(raster.image, reference.image, maskedOptions);
    size_t sameId = 0;
    for (size_t i = 0; i < reference.instanceIds.size(); ++i)
      sameId += raster.instanceIds[i] == reference.instanceIds[i];
    const double sameIdShare = double(sameId) / double(reference.instanceIds.size());
    std::printf("%s, all pixels: %s\n", name.c_str(), image::formatCompareText(all).c_str());
    std::printf("%s, %d+ px from shadow boundaries: %s\n", name.c_str(), kShadowBoundaryRadius + 1,
                image::formatCompareText(away).c_str());
    std::printf("%s, same instance id at %.3f%% of pixels\n", name.c_str(), 100.0 * sameIdShare);

    EXPECT_EQ(all.nonFinitePixels, 0u);
    EXPECT_GE(sameIdShare, 0.999);
    EXPECT_LE(away.shareOverThreshold, 0.01) << image::formatCompareText(away);
    EXPECT_GE(double(away.pixelCount), 0.7 * double(all.pixelCount)) << "the mask left too few pixels";
    EXPECT_LE(all.shareOverThreshold, 0.05) << image::formatCompareText(all);
    test::writeImagesOnFailure(name, raster.image, reference.image);
  }
};

TEST_F(RasterVsReference, BuiltinSceneWithDiffuseTeapotAgrees) {
  const scene::Scene scene = withoutReflectors(scene::makeBuiltinScene());
  expectAgreement(scene, scene.cameras.at(0), "builtin");
}

TEST_F(RasterVsReference, BuiltinSceneOverviewAgrees) {
  const scene::Scene scene = withoutReflectors(scene::makeBuiltinScene());
  expectAgreement(scene, scene.cameras.at(1), "overview");
}

TEST_F(RasterVsReference, SphereSceneWithDiffuseSphereAgrees) {
  const scene::Scene scene = withoutReflectors(scene::makeMirrorSphereScene());
  expectAgreement(scene, scene.cameras.at(0), "sphere");
}

TEST_F(RasterVsReference, TexturedGltfFileAgrees) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("specular_raster_vs_reference_" + std::to_string(::getpid()) + ".glb");
  scene::writeGltf(texturedScene(), path.string(), scene::GltfContainer::Binary);
  const scene::Scene scene = scene::loadGltf(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(scene.textures.size(), 1u);
  expectAgreement(scene, scene.cameras.at(0), "gltf");
}

}  // namespace
}  // namespace spec::reference

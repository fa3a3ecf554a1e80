// Base colour textures: sRGB decoded, bilinear, repeat-wrapped, times the
// base colour factor.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/image/tonemap.h"
#include "engine/scene/camera.h"
#include "tests/render/render_fixture.h"
#include "tests/support/test_output.h"

namespace spec::render::testing {
namespace {

using TextureTest = RenderTest;

// 4x4 texels: four 2x2 blocks, so block centres see one colour under bilinear.
scene::Texture blockTexture(const uint8_t (&colors)[4][3]) {
  scene::Texture texture;
  texture.name = "blocks";
  texture.width = 4;
  texture.height = 4;
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      const uint8_t* c = colors[(y / 2) * 2 + x / 2];
      texture.rgba8.insert(texture.rgba8.end(), {c[0], c[1], c[2], 255});
    }
  return texture;
}

TEST_F(TextureTest, PlaneSamplesItsBaseColourTexture) {
  const uint8_t colors[4][3] = {{255, 0, 0}, {0, 200, 0}, {40, 40, 240}, {128, 128, 128}};
  scene::Scene scene = planeScene(4.0f, glm::vec3(1.0f));
  scene.textures.push_back(blockTexture(colors));
  const glm::vec3 factor(0.9f, 0.8f, 1.0f);
  scene.materials[0].baseColorFactor = glm::vec4(factor, 1.0f);
  scene.materials[0].baseColorTexture = 0;
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, 3.0f));
  const scene::Camera camera = topCamera(3.0f, 60.0f);
  const RenderedFrame frame = render(scene, camera);

  int checked = 0;
  for (uint32_t y = 0; y < kSize; ++y) {
    for (uint32_t x = 0; x < kSize; ++x) {
      const std::optional<glm::vec3> point = planePoint(camera, x, y);
      if (!point || std::max(std::abs(point->x), std::abs(point->z)) > 2.0f) continue;
      // makePlane: u = x / size + 0.5, v = z / size + 0.5; texel row = v.
      const glm::vec2 uv(point->x / 4.0f + 0.5f, point->z / 4.0f + 0.5f);
      const glm::vec2 inBlock = glm::fract(uv * 2.0f);  // position within a 2x2 block
      // Only where the bilinear footprint stays inside one block.
      if (glm::any(glm::lessThan(inBlock, glm::vec2(0.3f))) ||
          glm::any(glm::greaterThan(inBlock, glm::vec2(0.7f))))
        continue;
      const int block = int(uv.y * 2.0f) * 2 + int(uv.x * 2.0f);
      glm::vec3 texel;
      for (int c = 0; c < 3; ++c) texel[c] = image::srgbToLinear(colors[block][c] / 255.0f);
      const glm::vec3 expected =
          expectedRadiance(scene, scene.materials[0], factor * texel, *point, camera.eye);
      const glm::vec3 actual(frame.image.at(x, y));
      EXPECT_LT(glm::length(actual - expected), 0.01f * glm::length(expected) + 1.0e-4f)
          << "pixel " << x << "," << y << " block " << block;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  writeTestImageOnFailure("radiance", frame.image);
}

TEST_F(TextureTest, RepeatWrapTilesUvsBeyondOne) {
  const uint8_t colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
  scene::Scene scene = planeScene(4.0f, glm::vec3(1.0f));
  for (scene::Vertex& v : scene.meshes[0].vertices) v.uv *= 2.0f;  // two tiles per side
  scene.textures.push_back(blockTexture(colors));
  scene.materials[0].baseColorTexture = 0;
  scene.lights.push_back(directionalLight({0.0f, -1.0f, 0.0f}, 3.0f));
  const scene::Camera camera = topCamera(3.0f, 60.0f);
  const RenderedFrame frame = render(scene, camera);
  // World (-1.5, -1.5) has uv (0.25, 0.25): block 0 (red); world (0.5, 0.5)
  // has uv (1.25, 1.25), wrapped to (0.25, 0.25): red again.
  for (glm::vec3 point : {glm::vec3(-1.5f, 0.0f, -1.5f), glm::vec3(0.5f, 0.0f, 0.5f)}) {
    glm::vec2 pixel;
    ASSERT_TRUE(scene::projectToPixel(camera, kSize, kSize, point, pixel));
    const glm::vec4 value = frame.image.at(uint32_t(pixel.x), uint32_t(pixel.y));
    EXPECT_GT(value.r, 0.5f);
    EXPECT_LT(value.g, 0.05f * value.r);
    EXPECT_LT(value.b, 0.05f * value.r);
  }
}

}  // namespace
}  // namespace spec::render::testing

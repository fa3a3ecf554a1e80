#pragma once
// Small scenes and helpers shared by the render tests: a plane in y = 0 seen
// straight down from +Y, the world point under a pixel, and a renderer run.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/renderer.h"
#include "engine/scene/scene.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::render::testing {

using spec::testing::writeTestImageOnFailure;

inline constexpr uint32_t kSize = 64;

// A diffuse-ish material (metallic 0, roughness 1) of base colour `color`.
scene::Material matteMaterial(glm::vec3 color);

// A scene holding one plane of side `size` at y = 0 (instance 0, material 0)
// and nothing else: add lights, boxes, textures as a test needs.
scene::Scene planeScene(float size, glm::vec3 color);

// Adds a closed box (own mesh, material and instance) centred at `center`;
// returns the instance index.
uint32_t addBox(scene::Scene& scene, glm::vec3 center, glm::vec3 halfExtents, glm::vec3 color);

scene::Light directionalLight(glm::vec3 direction, float lux);
scene::Light pointLight(glm::vec3 position, float candela);
scene::Light spotLight(glm::vec3 position, glm::vec3 direction, float candela, float innerRadians,
                       float outerRadians);

// Looks straight down at the origin from (0, height, 0); image right is +X,
// image up is -Z.
scene::Camera topCamera(float height, float yfovDegrees = 60.0f);

// Where the centre of pixel (x, y) sees the plane y = 0 (nullopt if it misses).
std::optional<glm::vec3> planePoint(const scene::Camera& camera, uint32_t x, uint32_t y);

// C++ shading.h: the radiance a matte-or-not surface at `point` (normal +Y)
// sends to the eye from every light, unshadowed, plus emissive.
glm::vec3 expectedRadiance(const scene::Scene& scene, const scene::Material& material,
                           glm::vec3 baseColor, glm::vec3 point, glm::vec3 eye);

// A GpuTest that uploads a scene and renders it at kSize x kSize.
class RenderTest : public spec::testing::GpuTest {
 protected:
  RenderedFrame render(const scene::Scene& scene, const scene::Camera& camera,
                       std::span<const FrameHook> hooks = {}, RendererOptions options = {});
  // The shadow plan of the last render (filled by render()).
  ShadowPlan lastShadowPlan;
};

}  // namespace spec::render::testing

#include "tests/render/render_fixture.h"

#include "engine/render/gpu_scene.h"
#include "engine/scene/camera.h"
#include "engine/scene/light_data.h"
#include "engine/scene/procedural.h"
#include "shared/shading.h"

namespace spec::render::testing {

scene::Material matteMaterial(glm::vec3 color) {
  scene::Material material;
  material.baseColorFactor = glm::vec4(color, 1.0f);
  material.metallic = 0.0f;
  material.roughness = 1.0f;
  return material;
}

scene::Scene planeScene(float size, glm::vec3 color) {
  scene::Scene scene;
  scene.meshes.push_back(scene::makePlane(size, 4));
  scene.materials.push_back(matteMaterial(color));
  scene::Instance plane;
  plane.name = "plane";
  scene.instances.push_back(plane);
  return scene;
}

uint32_t addBox(scene::Scene& scene, glm::vec3 center, glm::vec3 halfExtents, glm::vec3 color) {
  scene.meshes.push_back(scene::makeBox(halfExtents));
  scene.materials.push_back(matteMaterial(color));
  scene::Instance box;
  box.name = "box";
  box.mesh = uint32_t(scene.meshes.size() - 1);
  box.material = uint32_t(scene.materials.size() - 1);
  box.transform = glm::mat4(1.0f);
  box.transform[3] = glm::vec4(center, 1.0f);
  scene.instances.push_back(box);
  return uint32_t(scene.instances.size() - 1);
}

scene::Light directionalLight(glm::vec3 direction, float lux) {
  scene::Light light;
  light.type = scene::LightType::Directional;
  light.direction = glm::normalize(direction);
  light.intensity = lux;
  return light;
}

scene::Light pointLight(glm::vec3 position, float candela) {
  scene::Light light;
  light.type = scene::LightType::Point;
  light.position = position;
  light.intensity = candela;
  return light;
}

scene::Light spotLight(glm::vec3 position, glm::vec3 direction, float candela, float innerRadians,
                       float outerRadians) {
  scene::Light light;
  light.type = scene::LightType::Spot;
  light.position = position;
  light.direction = glm::normalize(direction);
  light.intensity = candela;
  light.innerConeAngle = innerRadians;
  light.outerConeAngle = outerRadians;
  return light;
}

scene::Camera topCamera(float height, float yfovDegrees) {
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, height, 0.0f);
  camera.target = glm::vec3(0.0f);
  camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
  camera.yfovDegrees = yfovDegrees;
  camera.znear = 0.1f;
  camera.zfar = 100.0f;
  return camera;
}

std::optional<glm::vec3> planePoint(const scene::Camera& camera, uint32_t x, uint32_t y) {
  const scene::Ray ray = scene::primaryRay(camera, kSize, kSize, float(x) + 0.5f, float(y) + 0.5f);
  if (ray.direction.y >= 0.0f) return std::nullopt;
  const float t = -ray.origin.y / ray.direction.y;
  return ray.origin + t * ray.direction;
}

glm::vec3 expectedRadiance(const scene::Scene& scene, const scene::Material& material,
                           glm::vec3 baseColor, glm::vec3 point, glm::vec3 eye) {
  const glm::vec3 n(0.0f, 1.0f, 0.0f);
  const glm::vec3 v = glm::normalize(eye - point);
  glm::vec3 radiance = material.emissive;
  for (const scene::Light& light : scene.lights)
    radiance += gpu_shared::shadeLight(scene::toLightData(light), point, n, v, baseColor,
                                       material.metallic, material.roughness);
  return radiance;
}

RenderedFrame RenderTest::render(const scene::Scene& scene, const scene::Camera& camera,
                                 std::span<const FrameHook> hooks, RendererOptions options) {
  GpuScene gpuScene = uploadScene(ctx(), commandPool(), scene);
  Renderer renderer = createRenderer(ctx(), commandPool(), gpuScene, kSize, kSize, options);
  RenderedFrame frame = renderToImage(ctx(), commandPool(), renderer, camera, hooks);
  lastShadowPlan = renderer.shadowPass.plan;
  destroyRenderer(device(), renderer);
  destroyGpuScene(device(), gpuScene);
  return frame;
}

}  // namespace spec::render::testing

#include "samples/demo/scene_animation.h"

#include <cstring>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "engine/base/error.h"
#include "engine/gpu/buffer.h"
#include "engine/render/scene_packing.h"
#include "engine/lighting/shadow_frusta.h"

namespace spec::demo {
namespace {

template <typename T>
void upload(const gpu::Context& ctx, VkCommandPool pool, const gpu::Buffer& buffer, const std::vector<T>& items) {
  if (!items.empty()) gpu::uploadToBuffer(ctx, pool, buffer, items.data(), items.size() * sizeof(T));
}

// The shadow frusta follow the lights, the scene's bounds and the focus (the
// reflectors' surroundings, when the renderer has one); the light count and so
// the layer count stay, so the buffers are rewritten in place.
void replanShadows(const gpu::Context& ctx, VkCommandPool pool, render::Renderer& renderer,
                   const std::optional<lighting::ShadowFocus>& focus) {
  const render::GpuScene& scene = *renderer.scene;
  render::ShadowPass& pass = renderer.shadowPass;
  if (pass.settings.focus) pass.settings.focus = focus;
  lighting::ShadowPlan plan = lighting::planShadows(scene.lightData, scene.boundsMin, scene.boundsMax, pass.settings);
  if (plan.layers.size() != pass.plan.layers.size()) fail("scene pose", "the shadow layer count changed");
  pass.plan = std::move(plan);
  upload(ctx, pool, pass.lightShadows, pass.plan.lights);
  upload(ctx, pool, pass.layerMatrices, pass.plan.layers);
  renderer.shadowsDrawn = false;
}

void poseExactHost(host::RenderHost& host, const scene::Scene& scene, const render::Renderer& renderer) {
  for (size_t i = 0; i < host.instances.size(); ++i)
    host::storeMatrix(scene.instances[i].transform, host.instances[i].objectToWorld);
  for (SpecularReflector& reflector : host.reflectors)
    host::storeMatrix(scene.instances.at(reflector.instance).transform, reflector.objectToWorld);
  std::memcpy(host.lights.data(), renderer.scene->lightData.data(), host.lights.size() * sizeof(SpecularLight));
  const render::ShadowPlan& plan = renderer.shadowPass.plan;
  std::memcpy(host.lightShadows.data(), plan.lights.data(), host.lightShadows.size() * sizeof(SpecularLightShadow));
  host.layerMatrices.clear();
  for (const glm::mat4& layer : plan.layers) {
    const float* m = glm::value_ptr(layer);
    host.layerMatrices.insert(host.layerMatrices.end(), m, m + 16);
  }
}

}  // namespace

void applyScenePose(const gpu::Context& ctx, VkCommandPool pool, reflection::ReflectionRenderer& r) {
  render::GpuScene& gpuScene = *r.gpuScene;
  render::PackedScene packed = render::packScene(*r.scene);
  if (packed.instances.size() != gpuScene.instanceData.size() || packed.lights.size() != gpuScene.lightData.size())
    fail("scene pose", "the instance or light count differs from the uploaded scene's");
  gpuScene.instanceData = std::move(packed.instances);
  gpuScene.lightData = std::move(packed.lights);
  gpuScene.boundsMin = packed.boundsMin;
  gpuScene.boundsMax = packed.boundsMax;
  gpuScene.instanceBounds = std::move(packed.instanceBounds);
  upload(ctx, pool, gpuScene.instances, gpuScene.instanceData);
  upload(ctx, pool, gpuScene.lights, gpuScene.lightData);
  const std::optional<lighting::ShadowFocus> focus = reflection::shadowFocus(*r.scene, r.shadowFocusMargin);
  replanShadows(ctx, pool, *r.renderer, focus);
  for (reflection::EnvMapReflector& reflector : r.envMap.reflectors)
    replanShadows(ctx, pool, reflector.capture.faceRenderer, focus);
  if (r.exact.context) poseExactHost(r.exact, *r.scene, *r.renderer);
}

}  // namespace spec::demo

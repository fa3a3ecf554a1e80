#include "tests/api/api_test_host.h"

#include <algorithm>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"

namespace spec::api_test {

TestHost createTestHost(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                        uint32_t size, const host::RenderHostOptions& options) {
  TestHost t;
  t.scene = scene;
  t.gpuScene = std::make_unique<render::GpuScene>(render::uploadScene(ctx, pool, t.scene));
  render::RendererOptions rendererOptions;
  rendererOptions.redrawShadowsEveryFrame = true;
  t.renderer = std::make_unique<render::Renderer>(
      render::createRenderer(ctx, pool, *t.gpuScene, size, size, rendererOptions));
  t.host = host::createRenderHost(ctx, pool, *t.renderer, t.scene, options);
  return t;
}

void destroyTestHost(VkDevice device, TestHost& t) {
  host::destroyRenderHost(t.host);
  if (t.renderer) render::destroyRenderer(device, *t.renderer);
  if (t.gpuScene) render::destroyGpuScene(device, *t.gpuScene);
  t = TestHost{};
}

void moveInstance(const gpu::Context& ctx, VkCommandPool pool, TestHost& t, uint32_t instance,
                  const glm::mat4& objectToWorld) {
  t.scene.instances.at(instance).transform = objectToWorld;
  gpu_shared::InstanceData& data = t.gpuScene->instanceData.at(instance);
  data.objectToWorld = objectToWorld;
  data.normalToWorld = glm::mat4(glm::transpose(glm::inverse(glm::mat3(objectToWorld))));
  gpu::uploadToBuffer(ctx, pool, t.gpuScene->instances, &data, sizeof(data),
                      VkDeviceSize(instance) * sizeof(data));
  // World bounds of the moved instance, for the shadow pass's culling.
  const scene::Mesh& mesh = t.scene.meshes[t.scene.instances[instance].mesh];
  render::WorldBounds bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
  for (const scene::Vertex& v : mesh.vertices) {
    const glm::vec3 p = glm::vec3(objectToWorld * glm::vec4(v.position, 1.0f));
    bounds.lo = glm::min(bounds.lo, p);
    bounds.hi = glm::max(bounds.hi, p);
  }
  t.gpuScene->instanceBounds.at(instance) = bounds;
  host::storeMatrix(objectToWorld, t.host.instances.at(instance).objectToWorld);
  for (SpecularReflector& reflector : t.host.reflectors)
    if (reflector.instance == instance) host::storeMatrix(objectToWorld, reflector.objectToWorld);
}

Frame renderFrame(const gpu::Context& ctx, VkCommandPool pool, TestHost& t,
                  const scene::Camera& camera, uint32_t frameSlot) {
  const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
    host::recordRenderHost(cmd, t.host, *t.renderer, camera, targets, frameSlot);
  };
  render::RenderedFrame rendered = render::renderToImage(ctx, pool, *t.renderer, camera, {&hook, 1});
  return {std::move(rendered.image), std::move(rendered.instanceIds)};
}

std::vector<gpu_shared::SolverResult> solverResultsOf(const gpu::Context& ctx, VkCommandPool pool,
                                                      TestHost& t, const scene::Camera& camera,
                                                      size_t count) {
  const VkDeviceSize bytes = count * sizeof(gpu_shared::SolverResult);
  gpu::Buffer copy = gpu::createBuffer(ctx, bytes, 0, gpu::MemoryDomain::Readback);
  VkDeviceSize written = 0;
  SpecularResult result = SPECULAR_ERROR_INTERNAL;
  const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
    host::recordRenderHost(cmd, t.host, *t.renderer, camera, targets, 0);
    result = specularCmdCopySolverResults(t.host.context, cmd, 0, 0, copy.buffer, 0, &written);
    gpu::bufferBarrier(cmd, copy.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  };
  render::renderToImage(ctx, pool, *t.renderer, camera, {&hook, 1});
  std::vector<gpu_shared::SolverResult> results;
  if (result == SPECULAR_SUCCESS && written == bytes) {
    gpu::invalidateBuffer(ctx.device, copy);
    const auto* got = static_cast<const gpu_shared::SolverResult*>(copy.mapped);
    results.assign(got, got + count);
  }
  gpu::destroyBuffer(ctx.device, copy);
  return results;
}

image::Mask idMask(const std::vector<uint32_t>& ids, uint32_t instance, uint32_t size) {
  image::Mask mask{size, size, std::vector<uint8_t>(ids.size(), 0)};
  for (size_t i = 0; i < ids.size(); ++i) mask.values[i] = ids[i] == instance + 1;
  return mask;
}

image::Mask both(const image::Mask& a, const image::Mask& b) {
  image::Mask m = a;
  for (size_t i = 0; i < m.values.size(); ++i) m.values[i] = a.values[i] && b.values[i];
  return m;
}

image::CompareResult compareOn(const image::ImageRGBA& a, const image::ImageRGBA& b,
                               const image::Mask& mask) {
  image::CompareOptions options;
  options.mask = &mask;
  return image::compareImages(a, b, options);
}

reference::ReferenceResult referenceOf(const scene::Scene& scene, const scene::Camera& camera,
                                       uint32_t size) {
  reference::ReferenceOptions options;
  options.width = options.height = size;
  options.threads = 2;
  options.progress = false;
  options.instanceIds = true;
  return reference::renderReference(scene, camera, options);
}

SpecularContextDesc testContextDesc(const gpu::Context& ctx, uint32_t framesInFlight) {
  return host::contextDescOnDevice(ctx, framesInFlight, VK_FORMAT_R32G32B32A32_SFLOAT,
                                   SPECULAR_MASK_SOURCE_ID_IMAGE);
}

}  // namespace spec::api_test

#include "samples/host/envmap_reflections.h"

#include <algorithm>
#include <exception>
#include <string>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "engine/scene/camera.h"
#include "envmap_reflection_frag.spv.h"
#include "reflector_surface_vert.spv.h"
#include "shared/reflection_passes.h"

namespace spec::reflection {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

VkPipeline createShadePipeline(VkDevice device, VkPipelineLayout layout) {
  VkShaderModule vertex = gpu::createShaderModule(device, spv_reflector_surface_vert);
  gpu::ScopeExit vertexGuard([&] { vkDestroyShaderModule(device, vertex, nullptr); });
  VkShaderModule fragment = gpu::createShaderModule(device, spv_envmap_reflection_frag);
  gpu::ScopeExit fragmentGuard([&] { vkDestroyShaderModule(device, fragment, nullptr); });
  gpu::GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.cullMode = VK_CULL_MODE_NONE;  // the depth test keeps the frontmost surface
  desc.depthTest = true;
  desc.depthWrite = true;
  desc.depthCompare = VK_COMPARE_OP_LESS;
  desc.colorFormats = {render::kColorFormat};
  desc.depthFormat = kDepthFormat;
  desc.blend = gpu::BlendMode::Additive;
  return gpu::createGraphicsPipeline(device, layout, desc);
}

}  // namespace

EnvMapReflections createEnvMapReflections(const gpu::Context& ctx, VkCommandPool pool,
                                          const render::GpuScene& scene,
                                          const render::FrameTargets& targets,
                                          std::vector<ReflectorSetup> reflectors,
                                          const EnvMapOptions& options) {
  if (!(options.znear > 0.0f))
    fail("environment map near plane", "must be positive");
  if (options.boxMin.has_value() != options.boxMax.has_value())
    fail("environment map parallax box", "needs both corners");
  if (options.boxMin && glm::any(glm::greaterThanEqual(*options.boxMin, *options.boxMax)))
    fail("environment map parallax box", "min must be below max on every axis");
  const VkDevice device = ctx.device;
  EnvMapReflections result;
  result.scene = &scene;
  result.options = options;
  gpu::ScopeExit cleanup([&] {
    if (std::uncaught_exceptions() > 0) destroyEnvMapReflections(device, result);
  });

  result.depth = gpu::createDepthStencilImage(ctx, targets.extent, 0, kDepthFormat);
  gpu::SamplerDesc cubeSampler;
  cubeSampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  cubeSampler.maxLod = 0.0f;
  result.cubeSampler = gpu::createSampler(device, cubeSampler);
  gpu::SamplerDesc nearest;
  nearest.filter = VK_FILTER_NEAREST;
  nearest.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  nearest.maxLod = 0.0f;
  result.idSampler = gpu::createSampler(device, nearest);

  const gpu::DescriptorBinding bindings[] = {
      {SPEC_REFLECT_BINDING_POSITIONS, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_ATTRIBUTES, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_INSTANCES, kStorage, kVertex | kFragment},
      {SPEC_REFLECT_BINDING_MATERIALS, kStorage, kFragment},
      {SPEC_REFLECT_BINDING_INSTANCE_IDS, kSampled, kFragment},
      {SPEC_REFLECT_BINDING_CUBE, kSampled, kFragment}};
  result.setLayout = gpu::createDescriptorSetLayout(device, bindings);
  const gpu::DescriptorBinding texture{SPEC_REFLECT_BINDING_BASE_COLOR, kSampled, kFragment};
  result.textureSetLayout = gpu::createDescriptorSetLayout(device, {&texture, 1});

  const uint32_t materials = uint32_t(scene.materialData.size());
  const uint32_t count = uint32_t(reflectors.size());
  const VkDescriptorPoolSize sizes[] = {{kStorage, 4 * std::max(count, 1u)},
                                        {kSampled, 2 * count + materials + 1}};
  result.pool = gpu::createDescriptorPool(device, count + materials + 1, sizes);
  result.materialSets = render::allocateBaseColorSets(device, result.pool, result.textureSetLayout, scene,
                                                      SPEC_REFLECT_BINDING_BASE_COLOR);

  for (ReflectorSetup& setup : reflectors) {
    if (setup.surface.instance >= scene.instanceData.size())
      fail("reflector instance " + std::to_string(setup.surface.instance), "out of range");
    EnvMapReflector& reflector = result.reflectors.emplace_back();
    reflector.setup = std::move(setup);
    reflector.capture =
        createCubeCapture(ctx, pool, scene, options.faceSize, options.renderer);
    reflector.set = gpu::allocateDescriptorSet(device, result.pool, result.setLayout);
    gpu::DescriptorWriter(reflector.set)
        .buffer(SPEC_REFLECT_BINDING_POSITIONS, kStorage, scene.positions.buffer)
        .buffer(SPEC_REFLECT_BINDING_ATTRIBUTES, kStorage, scene.attributes.buffer)
        .buffer(SPEC_REFLECT_BINDING_INSTANCES, kStorage, scene.instances.buffer)
        .buffer(SPEC_REFLECT_BINDING_MATERIALS, kStorage, scene.materials.buffer)
        .image(SPEC_REFLECT_BINDING_INSTANCE_IDS, kSampled, targets.instanceId.view,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, result.idSampler)
        .image(SPEC_REFLECT_BINDING_CUBE, kSampled, reflector.capture.cube.view,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, result.cubeSampler)
        .update(device);
  }

  const VkDescriptorSetLayout setLayouts[] = {result.setLayout, result.textureSetLayout};
  const VkPushConstantRange push{kVertex | kFragment, 0, sizeof(gpu_shared::EnvMapPush)};
  result.pipelineLayout = gpu::createPipelineLayout(device, setLayouts, {&push, 1});
  result.pipeline = createShadePipeline(device, result.pipelineLayout);
  if (ctx.timestampValidBits != 0)
    result.timestamps = gpu::createTimestampQueries(ctx, 2 * count + 1);
  return result;
}

void destroyEnvMapReflections(VkDevice device, EnvMapReflections& reflections) {
  if (reflections.timestamps.pool) gpu::destroyTimestampQueries(device, reflections.timestamps);
  if (reflections.pipeline) vkDestroyPipeline(device, reflections.pipeline, nullptr);
  if (reflections.pipelineLayout)
    vkDestroyPipelineLayout(device, reflections.pipelineLayout, nullptr);
  for (EnvMapReflector& reflector : reflections.reflectors)
    destroyCubeCapture(device, reflector.capture);
  if (reflections.pool) vkDestroyDescriptorPool(device, reflections.pool, nullptr);
  if (reflections.textureSetLayout)
    vkDestroyDescriptorSetLayout(device, reflections.textureSetLayout, nullptr);
  if (reflections.setLayout) vkDestroyDescriptorSetLayout(device, reflections.setLayout, nullptr);
  if (reflections.idSampler) vkDestroySampler(device, reflections.idSampler, nullptr);
  if (reflections.cubeSampler) vkDestroySampler(device, reflections.cubeSampler, nullptr);
  if (reflections.depth.image) gpu::destroyImage(device, reflections.depth);
  reflections = EnvMapReflections{};
}

void prepareEnvMapReflections(EnvMapReflections& reflections, const scene::Camera& camera,
                              VkExtent2D extent) {
  const float aspect = float(extent.width) / float(extent.height);
  reflections.viewProjection = scene::projectionMatrix(camera, aspect) * scene::viewMatrix(camera);
  reflections.eye = camera.eye;
  for (EnvMapReflector& reflector : reflections.reflectors)
    reflector.onScreen = boundsOnScreen(reflections.viewProjection, reflector.setup.boundsMin,
                                        reflector.setup.boundsMax);
}

namespace {

// Brackets a pass with timestamps when the device has them.
uint32_t beginTimed(VkCommandBuffer cmd, gpu::TimestampQueries& queries, const char* name) {
  return queries.pool ? gpu::beginPass(cmd, queries, name) : 0;
}
void endTimed(VkCommandBuffer cmd, gpu::TimestampQueries& queries, uint32_t pass) {
  if (queries.pool) gpu::endPass(cmd, queries, pass);
}

}  // namespace

void recordEnvMapReflections(VkCommandBuffer cmd, EnvMapReflections& reflections,
                             const render::FrameTargets& targets) {
  if (reflections.timestamps.pool) gpu::resetTimestamps(cmd, reflections.timestamps);
  const render::GpuScene& scene = *reflections.scene;
  const glm::vec3 boxMin = reflections.options.boxMin.value_or(scene.boundsMin);
  const glm::vec3 boxMax = reflections.options.boxMax.value_or(scene.boundsMax);
  const float zfar = 2.0f * glm::length(scene.boundsMax - scene.boundsMin) + 1.0f;
  bool any = false;
  for (EnvMapReflector& reflector : reflections.reflectors) {
    if (!reflector.onScreen) continue;
    any = true;
    const uint32_t timed = beginTimed(cmd, reflections.timestamps, "envmap capture");
    recordCubeCapture(cmd, reflector.capture, reflector.setup.surface.center,
                      reflections.options.znear, zfar);
    endTimed(cmd, reflections.timestamps, timed);
  }
  if (!any) return;

  const uint32_t timed = beginTimed(cmd, reflections.timestamps, "envmap shade");
  // The forward pass's colour writes before ours; ids become a sampled texture;
  // our depth image is discarded (cleared below).
  const VkImageMemoryBarrier2 before[] = {
      gpu::makeImageBarrier(targets.color.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, targets.colorUse.stage,
                            targets.colorUse.access, gpu::image_use::ColorAttachment.stage,
                            gpu::image_use::ColorAttachment.access),
      gpu::makeImageBarrier(targets.instanceId.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            targets.instanceIdUse.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            targets.instanceIdUse.stage, targets.instanceIdUse.access,
                            gpu::image_use::FragmentSampled.stage,
                            gpu::image_use::FragmentSampled.access),
      gpu::makeImageBarrier(reflections.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                            VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                            gpu::image_use::DepthStencilAttachment.stage,
                            gpu::image_use::DepthStencilAttachment.access,
                            gpu::image_use::DepthStencilAttachment.stage,
                            gpu::image_use::DepthStencilAttachment.access)};
  gpu::pipelineBarrier(cmd, {}, before);

  const VkRenderingAttachmentInfo color = gpu::renderingAttachment(
      targets.color.view, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_LOAD);
  VkClearValue farDepth{};
  farDepth.depthStencil = {1.0f, 0};
  const VkRenderingAttachmentInfo depth =
      gpu::renderingAttachment(reflections.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                               VK_ATTACHMENT_LOAD_OP_CLEAR, farDepth, VK_ATTACHMENT_STORE_OP_DONT_CARE);
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, targets.extent};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  gpu::setViewportAndScissor(cmd, targets.extent);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, reflections.pipeline);
  vkCmdBindIndexBuffer(cmd, scene.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  // Reflectors cover disjoint pixels (their instance ids), so one depth image
  // cleared once serves them all.
  for (const EnvMapReflector& reflector : reflections.reflectors) {
    if (!reflector.onScreen) continue;
    const uint32_t instance = reflector.setup.surface.instance;
    const gpu_shared::InstanceData& data = scene.instanceData[instance];
    const VkDescriptorSet sets[] = {reflector.set, reflections.materialSets[data.material]};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, reflections.pipelineLayout, 0, 2,
                            sets, 0, nullptr);
    gpu_shared::EnvMapPush push{};
    push.viewProjection = reflections.viewProjection;
    push.eye = reflections.eye;
    push.reflector = instance;
    push.boxMin = boxMin;
    push.boxMax = boxMax;
    push.flags = reflections.options.parallaxCorrected ? SPEC_ENVMAP_FLAG_PARALLAX : 0u;
    push.probeCenter = reflector.setup.surface.center;
    vkCmdPushConstants(cmd, reflections.pipelineLayout, kVertex | kFragment, 0, sizeof(push), &push);
    const render::MeshRange& mesh = scene.meshes[data.mesh];
    vkCmdDrawIndexed(cmd, mesh.indexCount, 1, mesh.firstIndex, 0, 0);
  }
  vkCmdEndRendering(cmd);

  // Back to the uses frame_targets.h promises.
  gpu::imageBarrier(cmd, targets.instanceId.image, VK_IMAGE_ASPECT_COLOR_BIT,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, targets.instanceIdUse.layout,
                    gpu::image_use::FragmentSampled.stage, VK_ACCESS_2_NONE,
                    targets.instanceIdUse.stage, targets.instanceIdUse.access);
  endTimed(cmd, reflections.timestamps, timed);
}

std::vector<gpu::PassTime> readEnvMapPassTimes(VkDevice device,
                                               const EnvMapReflections& reflections) {
  if (!reflections.timestamps.pool || reflections.timestamps.passNames.empty()) return {};
  // Summed over reflectors, in first-seen order.
  return gpu::readTimestampTotals(device, reflections.timestamps);
}

}  // namespace spec::reflection

#include "reflection/passes/exact_reflections.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/scope_exit.h"
#include "engine/scene/camera.h"
#include "reflection/passes/exact_pipelines.h"
#include "reflection/passes/exact_record.h"
#include "reflection/solver/cpu_solver.h"
#include "shared/reflection_passes.h"

namespace spec::reflection {

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkImageLayout kReadOnly = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

using gpu_shared::ReflectedInstance;
using gpu_shared::SolverResult;

// Timestamps around a pass when the device has them.
class Timed {
 public:
  Timed(VkCommandBuffer cmd, gpu::TimestampQueries& queries, const char* name)
      : cmd_(cmd), queries_(queries) {
    if (queries_.pool) pass_ = gpu::beginPass(cmd_, queries_, name);
  }
  ~Timed() {
    if (queries_.pool) gpu::endPass(cmd_, queries_, pass_);
  }
  Timed(const Timed&) = delete;
  Timed& operator=(const Timed&) = delete;

 private:
  VkCommandBuffer cmd_;
  gpu::TimestampQueries& queries_;
  uint32_t pass_ = 0;
};

// The CPU twin over all world vertices, split across the cores (it is
// re-entrant and each vertex is independent).
std::vector<SolverResult> solveAll(const gpu_shared::SolverParams& params,
                                   const std::vector<glm::vec4>& positions,
                                   const ReflectorCubeMap* cubeMap) {
  std::vector<SolverResult> results(positions.size());
  const size_t threads = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, 16);
  const size_t chunk = (positions.size() + threads - 1) / threads;
  std::vector<std::thread> workers;
  std::vector<std::exception_ptr> errors(threads);
  for (size_t begin = 0, worker = 0; begin < positions.size(); begin += chunk, ++worker) {
    const size_t end = std::min(positions.size(), begin + chunk);
    workers.emplace_back([&, begin, end, worker] {
      try {
        const std::vector<SolverResult> part = solveOnCpu(
            params, std::span<const glm::vec4>(positions.data() + begin, end - begin), cubeMap);
        std::copy(part.begin(), part.end(), results.begin() + std::ptrdiff_t(begin));
      } catch (...) {
        errors[worker] = std::current_exception();  // rethrown on the calling thread
      }
    });
  }
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return results;
}

void writeDescriptors(VkDevice device, const ExactReflections& r, ExactReflector& x) {
  const render::GpuScene& scene = *r.renderer->scene;
  const render::ShadowPass& shadows = r.renderer->shadowPass;
  gpu::DescriptorWriter(x.computeSet)
      .buffer(SPEC_COMPACT_BINDING_INDICES, kStorage, scene.indices.buffer)
      .buffer(SPEC_COMPACT_BINDING_RESULTS, kStorage, x.results.buffer)
      .buffer(SPEC_COMPACT_BINDING_REFLECTED, kStorage, r.reflectedInstances.buffer)
      .buffer(SPEC_COMPACT_BINDING_COMPACTED, kStorage, x.compacted.buffer)
      .buffer(SPEC_COMPACT_BINDING_COMMANDS, kStorage, x.commands.buffer)
      .update(device);
  gpu::DescriptorWriter(x.drawSet)
      .buffer(SPEC_REFLECT_BINDING_POSITIONS, kStorage, scene.positions.buffer)
      .buffer(SPEC_REFLECT_BINDING_ATTRIBUTES, kStorage, scene.attributes.buffer)
      .buffer(SPEC_REFLECT_BINDING_INSTANCES, kStorage, scene.instances.buffer)
      .buffer(SPEC_REFLECT_BINDING_MATERIALS, kStorage, scene.materials.buffer)
      .buffer(SPEC_REFLECT_BINDING_LIGHTS, kStorage, scene.lights.buffer)
      .buffer(SPEC_REFLECT_BINDING_SHADOWS, kStorage, shadows.lightShadows.buffer)
      .buffer(SPEC_REFLECT_BINDING_SHADOW_MATRICES, kStorage, shadows.layerMatrices.buffer)
      .image(SPEC_REFLECT_BINDING_SHADOW_MAP, kSampled, shadows.depth.view, kReadOnly,
             shadows.compareSampler)
      .buffer(SPEC_REFLECT_BINDING_RESULTS, kStorage, x.results.buffer)
      .buffer(SPEC_REFLECT_BINDING_REFLECTED, kStorage, r.reflectedInstances.buffer)
      .image(SPEC_REFLECT_BINDING_BACK_DEPTH, kSampled, x.backDepth.depthView, kReadOnly,
             r.pointSampler)
      .image(SPEC_REFLECT_BINDING_INSTANCE_IDS, kSampled, r.renderer->targets.instanceId.view,
             kReadOnly, r.pointSampler)
      .image(SPEC_REFLECT_BINDING_REFLECTION, kSampled, r.reflection.view, kReadOnly,
             r.pointSampler)
      .update(device);
}

}  // namespace

ExactReflections createExactReflections(const gpu::Context& ctx, VkCommandPool pool,
                                        const render::Renderer& renderer,
                                        const scene::Scene& scene,
                                        std::vector<ReflectorSetup> reflectors,
                                        const SolverOptions& solver, bool keepResults) {
  validateSolverOptions(solver);
  const render::GpuScene& gpuScene = *renderer.scene;
  if (scene.instances.size() != gpuScene.instanceData.size())
    fail("exact reflections", "the scene is not the one uploaded to the renderer's GpuScene");
  const VkDevice device = ctx.device;
  const VkExtent2D extent = renderer.targets.extent;
  ExactReflections r;
  r.renderer = &renderer;
  r.solver = solver;
  r.keepResults = keepResults;
  const bool gpuSolve = solver.device == SolverDevice::Gpu;
  gpu::ScopeExit cleanup([&] {
    if (std::uncaught_exceptions() > 0) destroyExactReflections(device, r);
  });
  r.layout = worldVertexLayout(scene);
  r.worldPositions = worldPositions(scene, r.layout);
  if (r.layout.count == 0) fail("exact reflections", "the scene has no vertices");
  if (gpuSolve) {
    r.worldPositionBuffer =
        gpu::createBuffer(ctx, r.worldPositions.size() * sizeof(glm::vec4),
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::DeviceLocal);
    gpu::uploadToBuffer(ctx, pool, r.worldPositionBuffer, r.worldPositions.data(),
                        r.worldPositions.size() * sizeof(glm::vec4));
    r.solverPass = createSolverPass(ctx);
    r.solverPool = createSolverDescriptorPool(device, std::max<uint32_t>(1, uint32_t(reflectors.size())));
  }
  r.depthRange = std::max(glm::length(gpuScene.boundsMax - gpuScene.boundsMin), 1.0e-3f);

  std::vector<ReflectedInstance> slots;
  uint32_t compactedTotal = 0;
  for (uint32_t i = 0; i < gpuScene.instanceData.size(); ++i) {
    const render::MeshRange& mesh = gpuScene.meshes[gpuScene.instanceData[i].mesh];
    if (mesh.indexCount == 0) continue;
    slots.push_back({i, r.layout.instanceBase[i], mesh.firstIndex, mesh.indexCount / 3,
                     compactedTotal, mesh.firstVertex, 0, 0});
    r.reflectedSlots.push_back(i);
    r.slotTriangles.push_back(mesh.indexCount / 3);
    r.slotCompactedFirst.push_back(compactedTotal);
    compactedTotal += mesh.indexCount;
  }
  if (slots.empty()) fail("exact reflections", "the scene has no triangles");
  if (slots.size() * sizeof(VkDrawIndexedIndirectCommand) > 65536)
    fail("exact reflections", "more than 3276 instances with triangles");
  r.reflectedInstances = gpu::createBuffer(ctx, slots.size() * sizeof(ReflectedInstance),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           gpu::MemoryDomain::DeviceLocal);
  gpu::uploadToBuffer(ctx, pool, r.reflectedInstances, slots.data(),
                      slots.size() * sizeof(ReflectedInstance));

  r.depthStencil = gpu::createDepthStencilImage(ctx, extent, 0, render::kDepthStencilFormat);
  r.reflection = gpu::createImage2D(ctx, extent, render::kColorFormat,
                                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  gpu::SamplerDesc nearest;
  nearest.filter = VK_FILTER_NEAREST;
  nearest.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  nearest.maxLod = 0.0f;
  r.pointSampler = gpu::createSampler(device, nearest);
  detail::createExactPipelines(device, r);

  const uint32_t count = uint32_t(reflectors.size());
  const uint32_t materials = uint32_t(gpuScene.materialData.size());
  const VkDescriptorPoolSize sizes[] = {{kStorage, 14 * std::max(count, 1u)},
                                        {kSampled, 4 * count + materials + 1}};
  r.descriptorPool = gpu::createDescriptorPool(device, 2 * count + materials + 1, sizes);
  r.materialSets = render::allocateBaseColorSets(device, r.descriptorPool, r.textureSetLayout, gpuScene,
                                                 SPEC_REFLECT_BINDING_BASE_COLOR);

  for (ReflectorSetup& setup : reflectors) {
    const uint32_t instance = setup.surface.instance;
    if (instance >= gpuScene.instanceData.size())
      fail("reflector instance " + std::to_string(instance),
           "out of range (" + std::to_string(gpuScene.instanceData.size()) + " instances)");
    ExactReflector& x = r.reflectors.emplace_back();
    x.setup = std::move(setup);
    x.closed = gpuScene.meshes[gpuScene.instanceData[instance].mesh].closed;
    const size_t resultBytes = size_t(r.layout.count) * sizeof(SolverResult);
    x.results = gpu::createBuffer(
        ctx, resultBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
        gpuSolve ? gpu::MemoryDomain::DeviceLocal : gpu::MemoryDomain::Upload);
    if (gpuSolve) {
      if (x.setup.model.evaluation == ReflectorEvaluation::CubeMap)
        x.cube = uploadReflectorCubeMap(ctx, pool, *x.setup.model.cubeMap);
      x.solverBindings =
          bindSolverBuffers(device, r.solverPass, r.solverPool, r.worldPositionBuffer.buffer,
                            x.results.buffer, x.cube.image.image ? &x.cube : nullptr);
      if (keepResults)
        x.resultsReadback =
            gpu::createBuffer(ctx, resultBytes, 0, gpu::MemoryDomain::Readback);
    }
    x.commands = gpu::createBuffer(
        ctx, slots.size() * sizeof(VkDrawIndexedIndirectCommand),
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT,
        gpu::MemoryDomain::DeviceLocal);
    x.compacted = gpu::createBuffer(
        ctx, size_t(compactedTotal) * sizeof(uint32_t),
        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
        gpu::MemoryDomain::DeviceLocal);
    x.backDepth = gpu::createDepthStencilImage(ctx, extent, VK_IMAGE_USAGE_SAMPLED_BIT,
                                               detail::kBackDepthFormat);
    x.computeSet = gpu::allocateDescriptorSet(device, r.descriptorPool, r.computeSetLayout);
    x.drawSet = gpu::allocateDescriptorSet(device, r.descriptorPool, r.drawSetLayout);
    writeDescriptors(device, r, x);
  }
  if (ctx.timestampValidBits != 0)
    r.timestamps = gpu::createTimestampQueries(ctx, 3 + 2 * std::max(count, 1u));
  return r;
}

void destroyExactReflections(VkDevice device, ExactReflections& r) {
  if (r.timestamps.pool) gpu::destroyTimestampQueries(device, r.timestamps);
  for (ExactReflector& x : r.reflectors) {
    if (x.results.buffer) gpu::destroyBuffer(device, x.results);
    if (x.resultsReadback.buffer) gpu::destroyBuffer(device, x.resultsReadback);
    if (x.cube.image.image) destroyReflectorCubeMap(device, x.cube);
    if (x.commands.buffer) gpu::destroyBuffer(device, x.commands);
    if (x.compacted.buffer) gpu::destroyBuffer(device, x.compacted);
    if (x.backDepth.image) gpu::destroyImage(device, x.backDepth);
  }
  const VkPipeline pipelines[] = {r.compactPipeline, r.backFacePipelines[0],
                                  r.backFacePipelines[1], r.maskPipeline, r.reflectedPipeline,
                                  r.compositePipeline};
  for (VkPipeline pipeline : pipelines)
    if (pipeline) vkDestroyPipeline(device, pipeline, nullptr);
  if (r.computeLayout) vkDestroyPipelineLayout(device, r.computeLayout, nullptr);
  if (r.drawLayout) vkDestroyPipelineLayout(device, r.drawLayout, nullptr);
  if (r.descriptorPool) vkDestroyDescriptorPool(device, r.descriptorPool, nullptr);
  const VkDescriptorSetLayout layouts[] = {r.computeSetLayout, r.drawSetLayout,
                                           r.textureSetLayout};
  for (VkDescriptorSetLayout layout : layouts)
    if (layout) vkDestroyDescriptorSetLayout(device, layout, nullptr);
  if (r.pointSampler) vkDestroySampler(device, r.pointSampler, nullptr);
  if (r.reflection.image) gpu::destroyImage(device, r.reflection);
  if (r.depthStencil.image) gpu::destroyImage(device, r.depthStencil);
  if (r.reflectedInstances.buffer) gpu::destroyBuffer(device, r.reflectedInstances);
  if (r.solverPool) vkDestroyDescriptorPool(device, r.solverPool, nullptr);
  if (r.solverPass.analyticSetLayout) destroySolverPass(device, r.solverPass);
  if (r.worldPositionBuffer.buffer) gpu::destroyBuffer(device, r.worldPositionBuffer);
  r = ExactReflections{};
}

void prepareExactReflections(ExactReflections& r, const scene::Camera& camera) {
  const VkExtent2D extent = r.renderer->targets.extent;
  r.viewProjection = render::frameData(camera, *r.renderer->scene, extent).viewProjection;
  r.eye = camera.eye;
  const auto start = std::chrono::steady_clock::now();
  const SolverView view = solverView(camera, extent.width, extent.height);
  for (ExactReflector& x : r.reflectors) {
    x.onScreen = boundsOnScreen(r.viewProjection, x.setup.boundsMin, x.setup.boundsMax);
    x.lastResults.clear();
    if (!x.onScreen) continue;
    x.params = makeSolverParams(x.setup.model, view, r.solver, r.layout.count);
    if (r.solver.device == SolverDevice::Cpu) {
      x.lastResults = solveAll(x.params, r.worldPositions, x.setup.model.cubeMap.get());
      std::memcpy(x.results.mapped, x.lastResults.data(),
                  x.lastResults.size() * sizeof(SolverResult));
    }
  }
  r.cpuSolveMilliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void recordExactReflections(VkCommandBuffer cmd, ExactReflections& r,
                            const render::FrameTargets& targets) {
  if (r.timestamps.pool) gpu::resetTimestamps(cmd, r.timestamps);
  if (std::none_of(r.reflectors.begin(), r.reflectors.end(),
                   [](const ExactReflector& x) { return x.onScreen; }))
    return;
  const bool gpuSolve = r.solver.device == SolverDevice::Gpu;
  if (gpuSolve) {
    Timed timed(cmd, r.timestamps, "solve");
    for (const ExactReflector& x : r.reflectors)
      if (x.onScreen) recordSolve(cmd, r.solverPass, x.solverBindings, x.params);
    for (const ExactReflector& x : r.reflectors)
      if (x.onScreen)
        solveResultsBarrier(cmd, x.results.buffer,
                            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                                VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT |
                                VK_PIPELINE_STAGE_2_COPY_BIT,
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  }
  {
    Timed timed(cmd, r.timestamps, "compact");
    detail::recordCompaction(cmd, r);
  }
  {
    Timed timed(cmd, r.timestamps, "back faces");
    for (const ExactReflector& x : r.reflectors)
      if (x.onScreen) detail::recordBackFaces(cmd, r, x);
  }
  // The instance ids become a texture for the mask passes.
  gpu::imageBarrier(cmd, targets.instanceId.image, VK_IMAGE_ASPECT_COLOR_BIT,
                    targets.instanceIdUse.layout, kReadOnly, targets.instanceIdUse.stage,
                    targets.instanceIdUse.access, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  for (const ExactReflector& x : r.reflectors) {
    if (!x.onScreen) continue;
    {
      Timed timed(cmd, r.timestamps, "reflected scene");
      detail::recordReflectedScene(cmd, r, x);
    }
    Timed timed(cmd, r.timestamps, "composite");
    detail::recordComposite(cmd, r, x, targets);
  }
  // Back to the uses frame_targets.h promises.
  gpu::imageBarrier(cmd, targets.instanceId.image, VK_IMAGE_ASPECT_COLOR_BIT, kReadOnly,
                    targets.instanceIdUse.layout, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_NONE, targets.instanceIdUse.stage, targets.instanceIdUse.access);
  if (gpuSolve && r.keepResults) {
    for (const ExactReflector& x : r.reflectors) {
      if (!x.onScreen) continue;
      const VkBufferCopy copy{0, 0, x.results.size};
      vkCmdCopyBuffer(cmd, x.results.buffer, x.resultsReadback.buffer, 1, &copy);
      gpu::bufferBarrier(cmd, x.resultsReadback.buffer, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                         VK_ACCESS_2_HOST_READ_BIT);
    }
  }
}

void collectExactResults(VkDevice device, ExactReflections& r) {
  if (r.solver.device == SolverDevice::Cpu) return;  // solved on the host already
  for (ExactReflector& x : r.reflectors) {
    x.lastResults.clear();
    if (!x.onScreen || !r.keepResults) continue;
    gpu::invalidateBuffer(device, x.resultsReadback);
    const auto* data = static_cast<const SolverResult*>(x.resultsReadback.mapped);
    x.lastResults.assign(data, data + r.layout.count);
  }
}

std::vector<gpu::PassTime> readExactPassTimes(VkDevice device, const ExactReflections& r) {
  if (!r.timestamps.pool || r.timestamps.passNames.empty()) return {};
  // Summed over reflectors, in first-seen order.
  return gpu::readTimestampTotals(device, r.timestamps);
}

}  // namespace spec::reflection

// specularCreateContext / specularDestroyContext: the module on the host's
// device. Nothing is recorded or submitted here; the stand-in images are
// cleared by the first recorded frame.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "engine/gpu/image.h"
#include "engine/gpu/memory_pool.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/scope_exit.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/api_state.h"
#include "reflection/api/distant_envmap.h"
#include "reflection/api/edge_pass.h"
#include "reflection/api/frame_slot.h"
#include "reflection/api/own_shadows.h"
#include "reflection/api/requirements.h"

namespace spec::reflection::api {
namespace {

constexpr uint32_t kMaxFramesInFlight = 8;
// The size of version 0.1's SpecularContextDesc: fields after it are optional.
constexpr uint32_t kContextDescSize01 = offsetof(SpecularContextDesc, deviceMemoryBudget);

SpecularContextDesc readDesc(const SpecularContextDesc* in) {
  checkStruct(in, SPECULAR_STRUCT_TYPE_CONTEXT_DESC, kContextDescSize01, "desc");
  SpecularContextDesc desc{};  // fields beyond the host's structSize stay zero
  std::memcpy(&desc, in, std::min<size_t>(in->structSize, sizeof(desc)));
  if (SPECULAR_VERSION_MAJOR(desc.headerVersion) != SPECULAR_VERSION_MAJOR(SPECULAR_HEADER_VERSION) ||
      SPECULAR_VERSION_MINOR(desc.headerVersion) > SPECULAR_VERSION_MINOR(SPECULAR_HEADER_VERSION))
    apiFail(SPECULAR_ERROR_STRUCT_VERSION,
            "desc.headerVersion " + std::to_string(SPECULAR_VERSION_MAJOR(desc.headerVersion)) + "." +
                std::to_string(SPECULAR_VERSION_MINOR(desc.headerVersion)) +
                " is not served by this library (" +
                std::to_string(SPECULAR_VERSION_MAJOR(SPECULAR_HEADER_VERSION)) + "." +
                std::to_string(SPECULAR_VERSION_MINOR(SPECULAR_HEADER_VERSION)) + ")");
  if (!desc.instance || !desc.physicalDevice || !desc.device)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.instance, physicalDevice and device must be set");
  if (!desc.getInstanceProcAddr || !desc.getDeviceProcAddr)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.getInstanceProcAddr and getDeviceProcAddr must be set");
  if (desc.framesInFlight < 1 || desc.framesInFlight > kMaxFramesInFlight)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.framesInFlight " + std::to_string(desc.framesInFlight) + " is not in 1.." +
                std::to_string(kMaxFramesInFlight));
  if (desc.colorFormat == VK_FORMAT_UNDEFINED)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.colorFormat must be the colour target's format");
  if (desc.maskSource != SPECULAR_MASK_SOURCE_DEPTH &&
      desc.maskSource != SPECULAR_MASK_SOURCE_ID_IMAGE)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.maskSource " + std::to_string(int(desc.maskSource)) + " is unknown");
  if (desc.solver != SPECULAR_SOLVER_ROBUST && desc.solver != SPECULAR_SOLVER_RH06)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.solver " + std::to_string(int(desc.solver)) + " is unknown");
  return desc;
}

SolverOptions solverOptions(const SpecularContextDesc& desc) {
  SolverOptions options;
  options.kind = desc.solver == SPECULAR_SOLVER_RH06 ? SolverKind::Rh06 : SolverKind::Robust;
  if (desc.maxIterations != 0) options.maxIterations = desc.maxIterations;
  if (desc.tolerancePixels != 0.0f) options.tolerancePx = desc.tolerancePixels;
  if (options.maxIterations > 1000)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.maxIterations " + std::to_string(options.maxIterations) + " is not in 1..1000");
  if (!(options.tolerancePx > 0.0f && options.tolerancePx <= 100.0f))
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "desc.tolerancePixels " + std::to_string(options.tolerancePx) + " is not in (0, 100]");
  return options;
}

// Every Vulkan function the module calls, loaded through the host's
// getInstanceProcAddr for its instance (engine/gpu/vulkan_api.h: one
// process-wide set, device-level entry points that dispatch on their handle,
// so getDeviceProcAddr is not needed). A function the module calls that the
// host's loader does not give is a bad desc, not a crash later.
void loadHostFunctions(const SpecularContextDesc& desc) {
  volkInitializeCustom(desc.getInstanceProcAddr);
  volkLoadInstance(desc.instance);
  const std::pair<const char*, bool> needed[] = {
      {"vkGetPhysicalDeviceProperties", vkGetPhysicalDeviceProperties != nullptr},
      {"vkGetPhysicalDeviceMemoryProperties", vkGetPhysicalDeviceMemoryProperties != nullptr},
      {"vkGetPhysicalDeviceQueueFamilyProperties",
       vkGetPhysicalDeviceQueueFamilyProperties != nullptr},
      {"vkCreateBuffer", vkCreateBuffer != nullptr},
      {"vkAllocateMemory", vkAllocateMemory != nullptr},
      {"vkCreateComputePipelines", vkCreateComputePipelines != nullptr},
      {"vkCmdDispatch", vkCmdDispatch != nullptr},
      {"vkCmdPipelineBarrier2", vkCmdPipelineBarrier2 != nullptr},
      {"vkCmdBeginRendering", vkCmdBeginRendering != nullptr},
  };
  for (const auto& [name, loaded] : needed)
    if (!loaded)
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
              std::string("desc.getInstanceProcAddr gives no ") + name + " for desc.instance");
}

// The host's handles as the engine/gpu helpers take them (nothing owned).
gpu::Context hostContext(const SpecularContextDesc& desc) {
  gpu::Context ctx;
  ctx.ownsDevice = false;
  ctx.instance = desc.instance;
  ctx.physicalDevice = desc.physicalDevice;
  ctx.device = desc.device;
  ctx.queueFamily = desc.queueFamilyIndex;
  vkGetPhysicalDeviceProperties(desc.physicalDevice, &ctx.properties);
  vkGetPhysicalDeviceMemoryProperties(desc.physicalDevice, &ctx.memoryProperties);
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(desc.physicalDevice, &count, nullptr);
  std::vector<VkQueueFamilyProperties> list(count);
  vkGetPhysicalDeviceQueueFamilyProperties(desc.physicalDevice, &count, list.data());
  if (desc.queueFamilyIndex >= count)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.queueFamilyIndex " +
                                                 std::to_string(desc.queueFamilyIndex) +
                                                 " is out of range (" + std::to_string(count) +
                                                 " families)");
  const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  if ((list[desc.queueFamilyIndex].queueFlags & wanted) != wanted)
    apiFail(SPECULAR_ERROR_UNSUPPORTED_DEVICE, "queue family " +
                                                   std::to_string(desc.queueFamilyIndex) +
                                                   " lacks graphics or compute");
  ctx.timestampValidBits = list[desc.queueFamilyIndex].timestampValidBits;
  ctx.allocationCallbacks = desc.allocationCallbacks;
  return ctx;
}

void createStandIns(SpecularContext_T& c) {
  allocating("the context's 1x1 stand-in images", [&] {
    c.white =
        gpu::createImage2D(c.gpu, {1, 1}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT);
    c.noShadows = gpu::createDepthStencilImage(
        c.gpu, {1, 1}, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
        kBackDepthFormat);
  });
  const VkAllocationCallbacks* cb = c.gpu.allocationCallbacks;
  c.noShadowsArrayView = gpu::createImageView(c.gpu.device, c.noShadows.image,
                                              VK_IMAGE_VIEW_TYPE_2D_ARRAY, kBackDepthFormat,
                                              VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1, cb);
  gpu::SamplerDesc point;
  point.filter = VK_FILTER_NEAREST;
  point.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  point.maxLod = 0.0f;
  c.pointSampler = gpu::createSampler(c.gpu.device, point, cb);
  gpu::SamplerDesc shadow;  // as the project's forward pass samples its shadow maps
  shadow.filter = VK_FILTER_LINEAR;
  shadow.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  shadow.compare = true;
  shadow.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  shadow.maxLod = 0.0f;
  c.shadowSampler = gpu::createSampler(c.gpu.device, shadow, cb);
}

void destroyContextObjects(SpecularContext_T& c) {
  const VkDevice device = c.gpu.device;
  for (FrameSlot& slot : c.slots) destroyFrameSlot(c.gpu, slot);
  for (Deferred& d : c.deferred) d.release();
  c.deferred.clear();
  for (auto& release : c.pendingReleases) release();
  for (auto& list : c.slotReleases)
    for (auto& release : list) release();
  for (auto& shape : c.shapes)
    if (shape->cube.image.image) destroyReflectorCubeMap(device, shape->cube);
  c.shapes.clear();
  c.meshes.clear();
  destroyOwnShadowPass(device, c.gpu.allocationCallbacks, c.ownShadowPass);
  destroyEdgePipelines(device, c.edgePipelines);
  destroyDistantPipelines(device, c.distantPipelines);
  destroyPipelines(device, c.pipelines);
  if (c.solverPass.analyticSetLayout) destroySolverPass(device, c.solverPass);
  const VkAllocationCallbacks* cb = c.gpu.allocationCallbacks;
  if (c.noShadowsArrayView) vkDestroyImageView(device, c.noShadowsArrayView, cb);
  if (c.noShadows.image) gpu::destroyImage(device, c.noShadows);
  if (c.white.image) gpu::destroyImage(device, c.white);
  if (c.pointSampler) vkDestroySampler(device, c.pointSampler, cb);
  if (c.shadowSampler) vkDestroySampler(device, c.shadowSampler, cb);
}

}  // namespace
}  // namespace spec::reflection::api

using namespace spec::reflection::api;

extern "C" {

SpecularResult specularCreateContext(const SpecularContextDesc* desc, SpecularContext* context) {
  PFN_specularLog log = nullptr;
  void* user = nullptr;
  if (desc && desc->sType == SPECULAR_STRUCT_TYPE_CONTEXT_DESC &&
      desc->structSize >= kContextDescSize01) {
    log = desc->log;
    user = desc->logUserData;
  }
  if (context) *context = nullptr;
  return guarded(log, user, "specularCreateContext", [&] {
    if (!context) apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "context (the output) is null");
    auto c = std::make_unique<SpecularContext_T>();
    c->desc = readDesc(desc);
    c->solver = solverOptions(c->desc);
    checkOwnShadowOptions(c->desc);
    c->edges = edgeOptions(c->desc);
    const RequirementCheck check =
        checkRequirements(c->desc.instance, c->desc.physicalDevice, c->desc.getInstanceProcAddr,
                          c->desc.colorFormat, VK_FORMAT_UNDEFINED,
                          c->desc.ownShadowMapSize ? kOwnShadowFormat : VK_FORMAT_UNDEFINED);
    if (!check.missing.empty())
      apiFail(check.missing.find(" lacks ") != std::string::npos ? SPECULAR_ERROR_UNSUPPORTED_FORMAT
                                                                 : SPECULAR_ERROR_UNSUPPORTED_DEVICE,
              check.missing);
    c->depthStencilFormat = check.depthStencilFormat;
    loadHostFunctions(c->desc);
    c->gpu = hostContext(c->desc);
    spec::gpu::MemoryPoolOptions memory;
    memory.blockSize = c->desc.memoryBlockSize;
    memory.budget = c->desc.deviceMemoryBudget;
    memory.allocationCallbacks = c->desc.allocationCallbacks;
    c->memoryPool = std::make_unique<spec::gpu::MemoryPool>(
        c->gpu.device, c->gpu.properties, c->gpu.memoryProperties, memory);
    c->gpu.memoryPool = c->memoryPool.get();
    spec::gpu::ScopeExit cleanup([&] {
      if (std::uncaught_exceptions() > 0) destroyContextObjects(*c);
    });
    createStandIns(*c);
    c->solverPass = spec::reflection::createSolverPass(
        c->gpu, (c->desc.disabledSkipRules & SPECULAR_SKIP_UNUSED_SOLVER_PIPELINES) != 0,
        c->desc.pipelineCache);
    c->pipelines = createPipelines(c->gpu.device, c->desc.pipelineCache, c->desc.colorFormat,
                                   c->depthStencilFormat, c->desc.maskSource,
                                   c->desc.allocationCallbacks);
    c->ownShadowPass = createOwnShadowPass(*c);
    createEdgeLayouts(*c);
    c->slots.resize(c->desc.framesInFlight);
    c->slotReleases.resize(c->desc.framesInFlight);
    *context = c.release();
  });
}

void specularDestroyContext(SpecularContext context) {
  if (!context) return;
  try {
    destroyContextObjects(*context);
  } catch (...) {
    // Destruction calls do not fail in Vulkan; nothing to report.
  }
  delete context;
}

}  // extern "C"

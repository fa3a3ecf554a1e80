#include "reflection/api/frame_slot.h"

#include <algorithm>
#include <string>

#include "engine/gpu/check.h"
#include "engine/gpu/descriptors.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/distant_envmap.h"
#include "reflection/api/own_shadows.h"
#include "shared/host_api.h"
#include "shared/host_edges.h"
#include "shared/render_types.h"
#include "shared/shading.h"
#include "shared/solver_types.h"

namespace spec::reflection::api {
namespace {

// A storage buffer beyond maxStorageBufferRange could not be bound: refused
// by its size, as a scene too large for the device.
void checkStorageRange(const gpu::Context& ctx, VkDeviceSize bytes, const std::string& what) {
  const VkDeviceSize range = ctx.properties.limits.maxStorageBufferRange;
  if (bytes > range)
    apiFail(SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY,
            what + " (" + std::to_string(bytes) + " bytes) exceed the device's maxStorageBufferRange (" +
                std::to_string(range) + " bytes): the frame has too many vertices or indices");
}

// Grows `buffer` to hold `bytes` (with headroom, so a scene that grows slowly
// does not reallocate every frame). Empty arrays still get 16 bytes: Vulkan has
// no empty buffers, and a descriptor needs one.
void ensureBuffer(const gpu::Context& ctx, gpu::Buffer& buffer, VkDeviceSize bytes,
                  VkBufferUsageFlags usage, gpu::MemoryDomain domain, const std::string& what) {
  bytes = std::max<VkDeviceSize>(bytes, 16);
  if (buffer.buffer && buffer.size >= bytes) return;
  if (buffer.buffer) gpu::destroyBuffer(ctx.device, buffer);
  const VkDeviceSize range = ctx.properties.limits.maxStorageBufferRange;
  if (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) checkStorageRange(ctx, bytes, what);
  allocating(what + " (" + std::to_string(bytes) + " bytes)", [&] {
    buffer = gpu::createBuffer(ctx, std::min(bytes + bytes / 2, std::max(range, bytes)), usage, domain);
  });
}

void destroyImages(VkDevice device, FrameSlot& slot) {
  if (slot.reflection.image) gpu::destroyImage(device, slot.reflection);
  if (slot.depthStencil.image) gpu::destroyImage(device, slot.depthStencil);
  if (slot.backDepth.image) gpu::destroyImage(device, slot.backDepth);
}

void destroyReflector(VkDevice device, SlotReflector& r) {
  gpu::Buffer* buffers[] = {&r.local,        &r.results,   &r.commands,  &r.compacted,
                            &r.edgeVertices, &r.edgeDraws, &r.edgeParams, &r.edgeWork,
                            &r.edgeDispatch, &r.edgeStats};
  for (gpu::Buffer* b : buffers)
    if (b->buffer) gpu::destroyBuffer(device, *b);
}

}  // namespace

void prepareFrameSlot(const SpecularContext_T& c, FrameSlot& slot, const SlotNeeds& needs) {
  const gpu::Context& ctx = c.gpu;
  const VkDevice device = ctx.device;
  const std::string name = "frame slot " + std::to_string(&slot - c.slots.data());
  // A failure below (out of memory) leaves the slot unrecorded and its images
  // and buffers either whole or absent, so the next frame starts over cleanly.
  slot.recorded = false;
  if (slot.extent.width != needs.extent.width || slot.extent.height != needs.extent.height) {
    destroyImages(device, slot);
    slot.extent = {0, 0};
    // RGBA32F, the depth-stencil (8 bytes a texel at most) and D32.
    const uint64_t bytes = uint64_t(needs.extent.width) * needs.extent.height * (16 + 8 + 4);
    allocating(name + "'s " + std::to_string(needs.extent.width) + "x" +
                   std::to_string(needs.extent.height) + " reflection and depth images (about " +
                   std::to_string(bytes) + " bytes)",
               [&] {
                 slot.reflection = gpu::createImage2D(
                     ctx, needs.extent, kReflectionFormat,
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
                 slot.depthStencil =
                     gpu::createDepthStencilImage(ctx, needs.extent, 0, c.depthStencilFormat);
                 slot.backDepth = gpu::createDepthStencilImage(
                     ctx, needs.extent, VK_IMAGE_USAGE_SAMPLED_BIT, kBackDepthFormat);
               });
    slot.extent = needs.extent;
  }
  constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  constexpr gpu::MemoryDomain kUpload = gpu::MemoryDomain::Upload;
  constexpr gpu::MemoryDomain kDevice = gpu::MemoryDomain::DeviceLocal;
  ensureBuffer(ctx, slot.instances, VkDeviceSize(needs.drawn) * sizeof(gpu_shared::HostInstance),
               kStorage, kUpload, name + "'s instance data");
  ensureBuffer(ctx, slot.lights, VkDeviceSize(needs.lights) * sizeof(gpu_shared::LightData),
               kStorage, kUpload, name + "'s lights");
  ensureBuffer(ctx, slot.lightShadows,
               VkDeviceSize(needs.lights) * sizeof(gpu_shared::LightShadow), kStorage, kUpload,
               name + "'s light shadows");
  ensureBuffer(ctx, slot.shadowMatrices, VkDeviceSize(needs.shadowLayers) * sizeof(glm::mat4),
               kStorage, kUpload, name + "'s shadow matrices");
  ensureBuffer(ctx, slot.initialCommands,
               VkDeviceSize(needs.instances) * sizeof(VkDrawIndexedIndirectCommand), 0, kUpload,
               name + "'s draw commands");
  ensureBuffer(ctx, slot.initialEdgeDraws,
               VkDeviceSize(needs.instances) * sizeof(VkDrawIndirectCommand), 0, kUpload,
               name + "'s edge draw commands");
  ensureBuffer(ctx, slot.initialEdgeDispatch, VkDeviceSize(needs.instances) * sizeof(glm::uvec4),
               0, kUpload, name + "'s edge dispatches");
  // The largest per-reflector buffers, refused before any of them is allocated.
  const std::string vertices = " of " + std::to_string(needs.worldVertices) + " world vertices";
  const std::string indices = " of " + std::to_string(needs.indices) + " indices";
  const std::string slots = " of " + std::to_string(needs.edgeVertices) + " slots";
  if (needs.reflectors > 0) {
    checkStorageRange(ctx, VkDeviceSize(needs.worldVertices) * sizeof(gpu_shared::SolverResult),
                      name + ": solver results" + vertices);
    checkStorageRange(ctx, VkDeviceSize(needs.indices) * sizeof(uint32_t),
                      name + ": compacted indices" + indices);
    checkStorageRange(ctx, VkDeviceSize(needs.edgeVertices) * sizeof(gpu_shared::HostEdgeVertex),
                      name + ": edge vertices" + slots);
  }
  if (slot.reflectors.size() < needs.reflectors) slot.reflectors.resize(needs.reflectors);
  for (uint32_t i = 0; i < needs.reflectors; ++i) {
    SlotReflector& r = slot.reflectors[i];
    const std::string reflector = name + ", reflector " + std::to_string(i) + ": ";
    ensureBuffer(ctx, r.local, VkDeviceSize(needs.worldVertices) * sizeof(glm::vec4), kStorage,
                 kDevice, reflector + "local positions" + vertices);
    ensureBuffer(ctx, r.results,
                 VkDeviceSize(needs.worldVertices) * sizeof(gpu_shared::SolverResult),
                 kStorage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,  // skipped ranges are filled
                 kDevice, reflector + "solver results" + vertices);
    ensureBuffer(ctx, r.commands,
                 VkDeviceSize(needs.instances) * sizeof(VkDrawIndexedIndirectCommand),
                 // Copied out by tests that count the reflected triangles drawn.
                 kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                 kDevice, reflector + "draw commands");
    ensureBuffer(ctx, r.compacted, VkDeviceSize(needs.indices) * sizeof(uint32_t),
                 kStorage | VK_BUFFER_USAGE_INDEX_BUFFER_BIT, kDevice,
                 reflector + "compacted indices" + indices);
    if (needs.edgeVertices == 0) continue;  // the paper's edges: no edge pass
    ensureBuffer(ctx, r.edgeVertices,
                 VkDeviceSize(needs.edgeVertices) * sizeof(gpu_shared::HostEdgeVertex), kStorage,
                 kDevice, reflector + "edge vertices" + slots);
    ensureBuffer(ctx, r.edgeDraws, VkDeviceSize(needs.instances) * sizeof(VkDrawIndirectCommand),
                 kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, kDevice,
                 reflector + "edge draw commands");
    ensureBuffer(ctx, r.edgeParams, sizeof(gpu_shared::HostEdgeParams), kStorage, kUpload,
                 reflector + "edge parameters");
    ensureBuffer(ctx, r.edgeWork, VkDeviceSize(needs.indices / 3) * sizeof(uint32_t), kStorage,
                 kDevice, reflector + "edge work list" + indices);
    ensureBuffer(ctx, r.edgeDispatch, VkDeviceSize(needs.instances) * sizeof(glm::uvec4),
                 kStorage | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, kDevice,
                 reflector + "edge dispatches");
    ensureBuffer(ctx, r.edgeStats, sizeof(SpecularEdgeStats), kStorage, kDevice,
                 reflector + "edge statistics");
  }

  // Per reflector: a compute set, a draw set, a solver set and the edge pass's
  // three; plus the mesh and texture sets. Sized with headroom, recreated when outgrown.
  const uint32_t reflectors = std::max(needs.reflectors, 1u);
  if (!slot.pool || slot.poolReflectors < reflectors || slot.poolMeshes < needs.meshSets ||
      slot.poolTextures < needs.textureSets) {
    if (slot.pool) vkDestroyDescriptorPool(device, slot.pool, ctx.allocationCallbacks);
    slot.poolReflectors = std::max(slot.poolReflectors, reflectors * 2);
    slot.poolMeshes = std::max(slot.poolMeshes, needs.meshSets * 2 + 4);
    slot.poolTextures = std::max(slot.poolTextures, needs.textureSets * 2 + 4);
    // + 1: the own shadow pass's instances set.
    const uint32_t sets = 6 * slot.poolReflectors + slot.poolMeshes + slot.poolTextures + 1;
    const VkDescriptorPoolSize sizes[] = {
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
         (5 + 5 + 2 + 11 + 1) * slot.poolReflectors + 4 * slot.poolMeshes + 1},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
         (4 + 1 + 1) * slot.poolReflectors + slot.poolTextures},
        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, slot.poolReflectors}};  // the edge pass's patch cube
    slot.pool = gpu::createDescriptorPool(device, sets, sizes, ctx.allocationCallbacks);
  } else {
    VK_CHECK(vkResetDescriptorPool(device, slot.pool, 0));
  }
}

void destroyFrameSlot(const gpu::Context& ctx, FrameSlot& slot) {
  const VkDevice device = ctx.device;
  destroyImages(device, slot);
  gpu::Buffer* buffers[] = {&slot.instances,       &slot.lights,
                            &slot.lightShadows,    &slot.shadowMatrices,
                            &slot.initialCommands, &slot.initialEdgeDraws,
                            &slot.initialEdgeDispatch};
  for (gpu::Buffer* b : buffers)
    if (b->buffer) gpu::destroyBuffer(device, *b);
  for (SlotReflector& r : slot.reflectors) {
    destroyReflector(device, r);
    destroyDistantCapture(ctx, r.distant);
  }
  destroyOwnShadowMaps(ctx, slot.ownShadows);
  if (slot.pool) vkDestroyDescriptorPool(device, slot.pool, ctx.allocationCallbacks);
  slot = FrameSlot{};
}

}  // namespace spec::reflection::api

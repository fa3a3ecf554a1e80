#include "reflection/api/cube_build.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/sampler.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/host_instance.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/triangle_bvh.h"

namespace spec::reflection::api {
namespace {

std::string describe(const glm::vec3& d) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.4f, %.4f, %.4f)", d.x, d.y, d.z);
  return text;
}

}  // namespace

float checkStarShaped(const SpecularReflectorShapeDesc& d, const SpecularMeshDesc& mesh,
                      const glm::vec3& origin) {
  if (!d.cpuPositions || !d.cpuIndices)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc: a MESH reflector needs cpuPositions and cpuIndices");
  float radius = 0.0f;
  std::vector<glm::vec3> positions(mesh.vertexCount);
  for (uint32_t i = 0; i < mesh.vertexCount; ++i) {
    const glm::vec3 p = positions[i] = glm::make_vec3(d.cpuPositions + 3 * size_t(i));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.cpuPositions: vertex " + std::to_string(i) + " is not finite");
    radius = std::max(radius, glm::length(p - origin));
  }
  for (uint32_t i = 0; i < mesh.indexCount; ++i)
    if (d.cpuIndices[i] >= mesh.vertexCount)
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
              "desc.cpuIndices: index " + std::to_string(d.cpuIndices[i]) + " is out of range (" +
                  std::to_string(mesh.vertexCount) + " vertices)");
  const TriangleBvh bvh(std::move(positions), std::vector<uint32_t>(d.cpuIndices, d.cpuIndices + mesh.indexCount));
  constexpr uint32_t kSamples = 8;
  const float beyond = 2.0f * radius + 1.0f;  // past every vertex
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < kSamples; ++y) {
      for (uint32_t x = 0; x < kSamples; ++x) {
        const glm::vec3 dir = glm::normalize(cubeFaceDirection(
            face, (float(x) + 0.5f) / float(kSamples), (float(y) + 0.5f) / float(kSamples)));
        const TriangleHit first = bvh.intersect(origin, dir, 0.0f, beyond);
        if (!first.found)
          apiFail(SPECULAR_ERROR_NOT_STAR_SHAPED,
                  "desc.mesh: the ray from O towards " + describe(dir) + " misses the mesh: O is not enclosed");
        // Beyond the first hit by more than float rounding (a ray through a
        // shared edge or vertex meets its triangles at the same distance).
        if (bvh.intersect(origin, dir, first.t * (1.0f + 1e-4f) + 1e-6f, beyond).found)
          apiFail(SPECULAR_ERROR_NOT_STAR_SHAPED,
                  "desc.mesh: not star-shaped around O: the ray towards " + describe(dir) +
                      " meets the surface twice");
      }
    }
  }
  return radius;
}

void recordCubeBuild(SpecularContext_T& c, VkCommandBuffer cmd, const SpecularMesh_T& mesh,
                     const glm::vec3& origin, uint32_t faceSize, float meshRadius,
                     GpuReflectorCubeMap& cube, ReflectorPatches* patches) {
  checkCubeFaceSize(faceSize);
  const VkDevice device = c.gpu.device;
  const VkAllocationCallbacks* cb = c.gpu.allocationCallbacks;
  // What the build uses, released with the next recorded frame's slot; queued
  // before it is created, so that a failure half-way (out of memory) leaks
  // nothing either. The cube map itself is the caller's to destroy.
  struct BuildResources {
    VkDevice device;
    const VkAllocationCallbacks* cb;
    std::array<VkImageView, 6> faces{}, depthFaces{}, patchFaces{};
    gpu::Image depth;
    gpu::Buffer entry;
    VkDescriptorPool pool = VK_NULL_HANDLE;
  };
  auto build = std::make_shared<BuildResources>(BuildResources{device, cb});
  c.pendingReleases.push_back([build] {
    if (build->pool) vkDestroyDescriptorPool(build->device, build->pool, build->cb);
    for (size_t f = 0; f < 6; ++f) {
      if (build->faces[f]) vkDestroyImageView(build->device, build->faces[f], build->cb);
      if (build->depthFaces[f]) vkDestroyImageView(build->device, build->depthFaces[f], build->cb);
      if (build->patchFaces[f]) vkDestroyImageView(build->device, build->patchFaces[f], build->cb);
    }
    if (build->depth.image) gpu::destroyImage(build->device, build->depth);
    if (build->entry.buffer) gpu::destroyBuffer(build->device, build->entry);
  });

  const uint64_t cubeBytes = uint64_t(faceSize) * faceSize * 6 * 16;
  allocating("the mesh reflector's " + std::to_string(faceSize) + "^2 x 6 RGBA32F cube map (" +
                 std::to_string(cubeBytes) + " bytes)",
             [&] {
               cube.image = gpu::createCubeImage(
                   c.gpu, faceSize, kCubeBuildColorFormat,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
             });
  gpu::SamplerDesc sampler;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.maxLod = 0.0f;
  cube.sampler = gpu::createSampler(device, sampler, cb);

  // The patch cube, R32_UINT, one word per texel: 1 << the patch of the
  // triangle there (0 where none is).
  if (patches) {
    allocating("the mesh reflector's patch cube (" + std::to_string(uint64_t(faceSize) * faceSize * 6 * 4) +
                   " bytes)",
               [&] {
                 patches->cube = gpu::createCubeImage(c.gpu, faceSize, kPatchCubeFormat,
                                                      VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
               });
    patches->layers = gpu::createImageView(device, patches->cube.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY, kPatchCubeFormat,
                                           VK_IMAGE_ASPECT_COLOR_BIT, 0, 6, 0, 1, cb);
    for (uint32_t f = 0; f < 6; ++f)
      build->patchFaces[f] = gpu::createImageView(device, patches->cube.image, VK_IMAGE_VIEW_TYPE_2D,
                                                  kPatchCubeFormat, VK_IMAGE_ASPECT_COLOR_BIT, f, 1, 0, 1, cb);
  }
  allocating("the mesh reflector's cube-map build depth (" + std::to_string(cubeBytes / 4) + " bytes)", [&] {
    build->depth = gpu::createDepthArrayImage(c.gpu, faceSize, 6, 0, kCubeBuildDepthFormat);
  });
  for (uint32_t f = 0; f < 6; ++f) {
    build->faces[f] = gpu::createImageView(device, cube.image.image, VK_IMAGE_VIEW_TYPE_2D, kCubeBuildColorFormat,
                                           VK_IMAGE_ASPECT_COLOR_BIT, f, 1, 0, 1, cb);
    build->depthFaces[f] = gpu::createImageView(device, build->depth.image, VK_IMAGE_VIEW_TYPE_2D,
                                                kCubeBuildDepthFormat, VK_IMAGE_ASPECT_DEPTH_BIT, f, 1, 0, 1, cb);
  }
  allocating("the mesh reflector's cube-map build entry (" + std::to_string(sizeof(gpu_shared::HostInstance)) +
                 " bytes)",
             [&] {
               build->entry = gpu::createBuffer(c.gpu, sizeof(gpu_shared::HostInstance),
                                                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
             });
  const gpu_shared::HostInstance instance = drawEntry(mesh, glm::mat4(1.0f), SpecularMaterial{}, 0, 0);
  std::memcpy(build->entry.mapped, &instance, sizeof(instance));
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 6}};
  build->pool = gpu::createDescriptorPool(device, 2, sizes, cb);

  const SpecularMeshDesc& d = mesh.desc;
  const VkDescriptorSet meshSet = gpu::allocateDescriptorSet(device, build->pool, c.pipelines.meshSet);
  constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  gpu::DescriptorWriter(meshSet)
      .buffer(SPEC_HOST_MESH_POSITIONS, kStorage, d.positions.buffer)
      .buffer(SPEC_HOST_MESH_NORMALS, kStorage, d.normals.buffer)
      .buffer(SPEC_HOST_MESH_UVS, kStorage, d.uvs.buffer ? d.uvs.buffer : d.positions.buffer)
      .buffer(SPEC_HOST_MESH_INDICES, kStorage, d.indexBuffer)
      .update(device);
  const VkDescriptorSet buildSet = gpu::allocateDescriptorSet(device, build->pool, c.pipelines.cubeBuildSet);
  gpu::DescriptorWriter(buildSet)
      .buffer(0, kStorage, build->entry.buffer)
      .buffer(1, kStorage, patches ? patches->patchOfTriangle.buffer : build->entry.buffer)
      .update(device);

  // Every face and its depth layer are their own subresources: the six
  // renderings need no barrier between them.
  gpu::transitionImage(cmd, cube.image.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::Undefined,
                       gpu::image_use::ColorAttachment);
  gpu::transitionImage(cmd, build->depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, gpu::image_use::Undefined,
                       gpu::image_use::DepthStencilAttachment);
  if (patches)
    gpu::transitionImage(cmd, patches->cube.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::Undefined,
                         gpu::image_use::ColorAttachment);
  const VkExtent2D extent{faceSize, faceSize};
  struct {
    glm::vec3 origin;
    uint32_t face;
    float nearPlane;
    float faceSize;
    uint32_t writePatches;
  } push{origin, 0, 0.0f, float(faceSize), patches ? 1u : 0u};
  static_assert(sizeof(push) == kCubeBuildPushBytes);
  // The mesh encloses O, so no point of it is nearer O than a sliver of its
  // size (the CPU check refuses a ray from O that misses it).
  push.nearPlane = 1e-4f * meshRadius;
  for (uint32_t face = 0; face < 6; ++face) {
    VkClearValue missing{};  // r = 0: no surface along the texel's ray
    VkClearValue farDepth{};
    farDepth.depthStencil = {1.0f, 0};
    const VkRenderingAttachmentInfo color = gpu::renderingAttachment(
        build->faces[face], gpu::image_use::ColorAttachment.layout, VK_ATTACHMENT_LOAD_OP_CLEAR, missing);
    const VkRenderingAttachmentInfo depth =
        gpu::renderingAttachment(build->depthFaces[face], gpu::image_use::DepthStencilAttachment.layout,
                                 VK_ATTACHMENT_LOAD_OP_CLEAR, farDepth, VK_ATTACHMENT_STORE_OP_DONT_CARE);
    // Without patches the second attachment is none: its writes are dropped.
    const VkRenderingAttachmentInfo colors[] = {
        color, gpu::renderingAttachment(patches ? build->patchFaces[face] : VK_NULL_HANDLE,
                                        gpu::image_use::ColorAttachment.layout, VK_ATTACHMENT_LOAD_OP_CLEAR, missing)};
    gpu::beginRendering(cmd, extent, colors, &depth);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, c.pipelines.cubeBuild);
    const VkDescriptorSet sets[] = {meshSet, buildSet};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, c.pipelines.cubeBuildLayout, 0, 2, sets, 0,
                            nullptr);
    push.face = face;
    vkCmdPushConstants(cmd, c.pipelines.cubeBuildLayout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                       0, sizeof(push), &push);
    vkCmdDraw(cmd, d.indexCount, 1, 0, 0);
    vkCmdEndRendering(cmd);
  }
  gpu::transitionImage(cmd, cube.image.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::ColorAttachment,
                       gpu::image_use::ComputeSampled);
  // The patch passes read it as storage (GENERAL) in later frames.
  if (patches)
    gpu::imageBarrier(cmd, patches->cube.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::ColorAttachment.layout,
                      VK_IMAGE_LAYOUT_GENERAL, gpu::image_use::ColorAttachment.stage,
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace spec::reflection::api

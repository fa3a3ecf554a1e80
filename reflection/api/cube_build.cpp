#include "reflection/api/cube_build.h"

#include <algorithm>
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
#include "engine/gpu/sampler.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/host_instance.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection::api {
namespace {

std::string describe(const glm::vec3& d) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.4f, %.4f, %.4f)", d.x, d.y, d.z);
  return text;
}

// Distances along the ray at which it meets a triangle (Moller-Trumbore).
void hits(const glm::vec3& o, const glm::vec3& d, const float* p, const uint32_t* indices,
          uint32_t indexCount, std::vector<float>& out) {
  out.clear();
  for (uint32_t i = 0; i < indexCount; i += 3) {
    const glm::vec3 a = glm::make_vec3(p + 3 * size_t(indices[i]));
    const glm::vec3 e1 = glm::make_vec3(p + 3 * size_t(indices[i + 1])) - a;
    const glm::vec3 e2 = glm::make_vec3(p + 3 * size_t(indices[i + 2])) - a;
    const glm::vec3 q = glm::cross(d, e2);
    const float det = glm::dot(e1, q);
    if (std::abs(det) < 1e-20f) continue;
    const glm::vec3 s = o - a;
    const float u = glm::dot(s, q) / det;
    const glm::vec3 r = glm::cross(s, e1);
    const float v = glm::dot(d, r) / det;
    if (u < 0.0f || v < 0.0f || u + v > 1.0f) continue;
    const float t = glm::dot(e2, r) / det;
    if (t > 0.0f) out.push_back(t);
  }
}

constexpr uint32_t kTilesPerSide = 16;

// A cone of directions: unit axis and the cosine of its half-angle.
struct Cone {
  glm::vec3 axis;
  float halfAngle;  // radians
};

Cone coneOf(const glm::vec3* directions, int count) {
  glm::vec3 sum(0.0f);
  for (int i = 0; i < count; ++i) sum += directions[i];
  Cone cone{glm::vec3(0, 0, 1), float(M_PI)};  // everything, when the axis is undefined
  if (glm::length(sum) < 1e-6f) return cone;
  cone.axis = glm::normalize(sum);
  float widest = 0.0f;
  for (int i = 0; i < count; ++i)
    widest = std::max(widest, std::acos(glm::clamp(glm::dot(cone.axis, directions[i]), -1.0f, 1.0f)));
  // A cap wider than a hemisphere is not convex on the sphere: take all.
  cone.halfAngle = widest < 0.5f * float(M_PI) ? widest : float(M_PI);
  return cone;
}

}  // namespace

std::vector<uint32_t> binTriangles(const float* positions, const uint32_t* indices,
                                   uint32_t indexCount, const glm::vec3& origin) {
  const uint32_t tileCount = 6 * kTilesPerSide * kTilesPerSide;
  std::vector<Cone> tiles(tileCount);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < kTilesPerSide; ++y) {
      for (uint32_t x = 0; x < kTilesPerSide; ++x) {
        const float s0 = float(x) / kTilesPerSide, s1 = float(x + 1) / kTilesPerSide;
        const float t0 = float(y) / kTilesPerSide, t1 = float(y + 1) / kTilesPerSide;
        const glm::vec3 corners[] = {glm::normalize(cubeFaceDirection(face, s0, t0)),
                                     glm::normalize(cubeFaceDirection(face, s1, t0)),
                                     glm::normalize(cubeFaceDirection(face, s0, t1)),
                                     glm::normalize(cubeFaceDirection(face, s1, t1))};
        tiles[(face * kTilesPerSide + y) * kTilesPerSide + x] = coneOf(corners, 4);
      }
    }
  }
  std::vector<float> tileCos(tileCount), tileSin(tileCount);
  for (uint32_t t = 0; t < tileCount; ++t) {
    tileCos[t] = std::cos(tiles[t].halfAngle);
    tileSin[t] = std::sin(tiles[t].halfAngle);
  }
  std::vector<std::vector<uint32_t>> lists(tileCount);
  for (uint32_t i = 0; i + 2 < indexCount; i += 3) {
    glm::vec3 d[3];
    bool degenerate = false;
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 v = glm::make_vec3(positions + 3 * size_t(indices[i + k])) - origin;
      degenerate |= glm::length(v) < 1e-12f;
      d[k] = degenerate ? glm::vec3(0.0f) : glm::normalize(v);
    }
    const Cone triangle = degenerate ? Cone{glm::vec3(0, 0, 1), float(M_PI)} : coneOf(d, 3);
    // The cones meet when the angle between their axes is at most the sum S
    // of their half angles (and 1e-3 of slack): for S < pi, when the axes' dot
    // is at least cos S = cos a cos b - sin a sin b, with no acos per tile
    // (start-up of a mesh reflector spent most of its CPU time here).
    const float b = triangle.halfAngle + 1e-3f;
    const float cosB = std::cos(b), sinB = std::sin(b);
    for (uint32_t t = 0; t < tileCount; ++t) {
      const bool meets = tiles[t].halfAngle + b >= float(M_PI) ||
                         glm::clamp(glm::dot(tiles[t].axis, triangle.axis), -1.0f, 1.0f) >=
                             tileCos[t] * cosB - tileSin[t] * sinB;
      if (meets) lists[t].push_back(i / 3);
    }
  }
  std::vector<uint32_t> bins(tileCount + 1, 0);
  for (uint32_t t = 0; t < tileCount; ++t) bins[t + 1] = bins[t] + uint32_t(lists[t].size());
  for (const std::vector<uint32_t>& list : lists) bins.insert(bins.end(), list.begin(), list.end());
  return bins;
}

float checkStarShaped(const SpecularReflectorShapeDesc& d, const SpecularMeshDesc& mesh,
                      const glm::vec3& origin) {
  if (!d.cpuPositions || !d.cpuIndices)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc: a MESH reflector needs cpuPositions and cpuIndices");
  float radius = 0.0f;
  for (uint32_t i = 0; i < mesh.vertexCount; ++i) {
    const glm::vec3 p = glm::make_vec3(d.cpuPositions + 3 * size_t(i));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "desc.cpuPositions: vertex " + std::to_string(i) + " is not finite");
    radius = std::max(radius, glm::length(p - origin));
  }
  for (uint32_t i = 0; i < mesh.indexCount; ++i)
    if (d.cpuIndices[i] >= mesh.vertexCount)
      apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
              "desc.cpuIndices: index " + std::to_string(d.cpuIndices[i]) + " is out of range (" +
                  std::to_string(mesh.vertexCount) + " vertices)");
  constexpr uint32_t kSamples = 8;
  std::vector<float> t;
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < kSamples; ++y) {
      for (uint32_t x = 0; x < kSamples; ++x) {
        const glm::vec3 dir = glm::normalize(cubeFaceDirection(
            face, (float(x) + 0.5f) / float(kSamples), (float(y) + 0.5f) / float(kSamples)));
        hits(origin, dir, d.cpuPositions, d.cpuIndices, mesh.indexCount, t);
        if (t.empty())
          apiFail(SPECULAR_ERROR_NOT_STAR_SHAPED,
                  "desc.mesh: the ray from O towards " + describe(dir) + " misses the mesh: O is not enclosed");
        std::sort(t.begin(), t.end());
        // Hits on a shared edge or vertex repeat the same distance.
        if (t.back() > t.front() * (1.0f + 1e-4f) + 1e-6f)
          apiFail(SPECULAR_ERROR_NOT_STAR_SHAPED,
                  "desc.mesh: not star-shaped around O: the ray towards " + describe(dir) +
                      " meets the surface twice");
      }
    }
  }
  return radius;
}

void recordCubeBuild(SpecularContext_T& c, VkCommandBuffer cmd, const SpecularMesh_T& mesh,
                     const glm::vec3& origin, uint32_t faceSize, const std::vector<uint32_t>& bins,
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
    VkImageView layers = VK_NULL_HANDLE;
    gpu::Buffer entry, tiles;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    gpu::Image noPatches;  // 1x1 stand-in for binding 4 of a shape with no patches
    VkImageView noPatchLayers = VK_NULL_HANDLE;
  };
  auto build = std::make_shared<BuildResources>(BuildResources{device, cb});
  c.pendingReleases.push_back([build] {
    if (build->pool) vkDestroyDescriptorPool(build->device, build->pool, build->cb);
    if (build->layers) vkDestroyImageView(build->device, build->layers, build->cb);
    if (build->entry.buffer) gpu::destroyBuffer(build->device, build->entry);
    if (build->tiles.buffer) gpu::destroyBuffer(build->device, build->tiles);
    if (build->noPatchLayers) vkDestroyImageView(build->device, build->noPatchLayers, build->cb);
    if (build->noPatches.image) gpu::destroyImage(build->device, build->noPatches);
  });

  const uint64_t cubeBytes = uint64_t(faceSize) * faceSize * 6 * 16;
  allocating("the mesh reflector's " + std::to_string(faceSize) + "^2 x 6 RGBA32F cube map (" +
                 std::to_string(cubeBytes) + " bytes)",
             [&] {
               cube.image = gpu::createCubeImage(
                   c.gpu, faceSize, VK_FORMAT_R32G32B32A32_SFLOAT,
                   VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT);
             });
  // The patch cube (or its stand-in), R32_UINT, one word per texel.
  gpu::Image& patchImage = patches ? patches->cube : build->noPatches;
  const uint32_t patchFaceSize = patches ? faceSize : 1;
  allocating("the mesh reflector's patch cube (" +
                 std::to_string(uint64_t(patchFaceSize) * patchFaceSize * 6 * 4) + " bytes)",
             [&] {
               patchImage = gpu::createCubeImage(c.gpu, patchFaceSize, VK_FORMAT_R32_UINT,
                                                 VK_IMAGE_USAGE_STORAGE_BIT);
             });
  VkImageView& patchLayers = patches ? patches->layers : build->noPatchLayers;
  patchLayers = gpu::createImageView(device, patchImage.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                                     VK_FORMAT_R32_UINT, VK_IMAGE_ASPECT_COLOR_BIT, 0, 6, 0, 1, cb);
  gpu::SamplerDesc sampler;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.maxLod = 0.0f;
  cube.sampler = gpu::createSampler(device, sampler, cb);

  build->layers = gpu::createImageView(device, cube.image.image, VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                                       VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_ASPECT_COLOR_BIT, 0,
                                       6, 0, 1, cb);
  const VkImageView layers = build->layers;
  allocating("the mesh reflector's cube-map build buffers (" +
                 std::to_string(sizeof(gpu_shared::HostInstance) + bins.size() * sizeof(uint32_t)) +
                 " bytes)",
             [&] {
               build->entry =
                   gpu::createBuffer(c.gpu, sizeof(gpu_shared::HostInstance),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
               build->tiles =
                   gpu::createBuffer(c.gpu, bins.size() * sizeof(uint32_t),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
             });
  const gpu::Buffer& entry = build->entry;
  const gpu::Buffer& tiles = build->tiles;
  const gpu_shared::HostInstance instance = drawEntry(mesh, glm::mat4(1.0f), SpecularMaterial{}, 0, 0);
  std::memcpy(entry.mapped, &instance, sizeof(instance));
  std::memcpy(tiles.mapped, bins.data(), bins.size() * sizeof(uint32_t));
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 7},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 2}};
  build->pool = gpu::createDescriptorPool(device, 2, sizes, cb);
  const VkDescriptorPool pool = build->pool;

  const SpecularMeshDesc& d = mesh.desc;
  const VkDescriptorSet meshSet = gpu::allocateDescriptorSet(device, pool, c.pipelines.meshSet);
  constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  gpu::DescriptorWriter(meshSet)
      .buffer(SPEC_HOST_MESH_POSITIONS, kStorage, d.positions.buffer)
      .buffer(SPEC_HOST_MESH_NORMALS, kStorage, d.normals.buffer)
      .buffer(SPEC_HOST_MESH_UVS, kStorage, d.uvs.buffer ? d.uvs.buffer : d.positions.buffer)
      .buffer(SPEC_HOST_MESH_INDICES, kStorage, d.indexBuffer)
      .update(device);
  const VkDescriptorSet buildSet = gpu::allocateDescriptorSet(device, pool, c.pipelines.cubeBuildSet);
  gpu::DescriptorWriter(buildSet)
      .buffer(0, kStorage, entry.buffer)
      .image(1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, layers, VK_IMAGE_LAYOUT_GENERAL)
      .buffer(2, kStorage, tiles.buffer)
      .buffer(3, kStorage, patches ? patches->patchOfTriangle.buffer : tiles.buffer)
      .image(4, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, patchLayers, VK_IMAGE_LAYOUT_GENERAL)
      .update(device);

  gpu::transitionImage(cmd, cube.image.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::Undefined,
                       gpu::image_use::ComputeStorageWrite);
  gpu::transitionImage(cmd, patchImage.image, VK_IMAGE_ASPECT_COLOR_BIT, gpu::image_use::Undefined,
                       gpu::image_use::ComputeStorageWrite);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c.pipelines.cubeBuild);
  const VkDescriptorSet sets[] = {meshSet, buildSet};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, c.pipelines.cubeBuildLayout, 0, 2,
                          sets, 0, nullptr);
  struct {
    glm::vec3 origin;
    uint32_t faceSize;
    uint32_t triangleCount;
    uint32_t writePatches;
  } push{origin, faceSize, d.indexCount / 3, patches ? 1u : 0u};
  vkCmdPushConstants(cmd, c.pipelines.cubeBuildLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push),
                     &push);
  vkCmdDispatch(cmd, (faceSize + 7) / 8, (faceSize + 7) / 8, 6);
  gpu::transitionImage(cmd, cube.image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                       gpu::image_use::ComputeStorageWrite, gpu::image_use::ComputeSampled);
  // The patch passes read it as storage (GENERAL) in later frames.
  gpu::imageBarrier(cmd, patchImage.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_GENERAL,
                    VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
}

}  // namespace spec::reflection::api

#include "reflection/api/reflector_patches.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <string>

#include "reflection/api/api_errors.h"

namespace spec::reflection::api {
namespace {

// A concave region smaller than this is left in patch 0: a few triangles'
// second reflection is a speck, not worth a solve of every vertex.
constexpr uint32_t kMinPatchTriangles = 8;
// An edge is concave when its normals converge at a curvature above this
// over the mesh's size (a curvature radius of 50 sizes is flat).
constexpr float kConcaveCurvature = 0.02f;

// Union-find over triangles sharing a vertex.
uint32_t root(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<glm::vec3> areaWeightedNormals(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                                           uint32_t indexCount) {
  std::vector<glm::vec3> normals(vertexCount, glm::vec3(0.0f));
  for (uint32_t t = 0; t < indexCount / 3; ++t) {
    const uint32_t* i = indices + 3 * t;
    const glm::vec3 a = vertexPosition(positions, i[0]), b = vertexPosition(positions, i[1]),
                    c = vertexPosition(positions, i[2]);
    const glm::vec3 n = glm::cross(b - a, c - a);  // area-weighted
    for (int k = 0; k < 3; ++k) normals[i[k]] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f);
  }
  return normals;
}

PatchSplit splitIntoPatches(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                            uint32_t indexCount, float size) {
  const uint32_t triangles = indexCount / 3;
  const std::vector<glm::vec3> normals = areaWeightedNormals(positions, vertexCount, indices, indexCount);
  const float threshold = kConcaveCurvature / size;
  std::vector<uint8_t> concave(triangles, 0);
  for (uint32_t t = 0; t < triangles; ++t) {
    const uint32_t* i = indices + 3 * t;
    for (int k = 0; k < 3; ++k) {
      const uint32_t u = i[k], v = i[(k + 1) % 3];
      const glm::vec3 along = vertexPosition(positions, v) - vertexPosition(positions, u);
      const float squared = glm::dot(along, along);
      // dot(dn, dp) / |dp|^2: the normal curvature along the edge, negative
      // where the normals converge (the surface curves inwards).
      if (squared > 0.0f && glm::dot(normals[v] - normals[u], along) < -threshold * squared) concave[t] = 1;
    }
  }
  // Connected regions of one class (sharing a vertex).
  std::vector<uint32_t> parent(triangles);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<uint32_t> firstAtVertex(2 * size_t(vertexCount), UINT32_MAX);  // per class
  for (uint32_t t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      uint32_t& first = firstAtVertex[2 * size_t(indices[3 * t + k]) + concave[t]];
      if (first == UINT32_MAX) first = t;
      else parent[root(parent, t)] = root(parent, first);
    }
  }
  std::vector<uint32_t> regionSize(triangles, 0);
  for (uint32_t t = 0; t < triangles; ++t) ++regionSize[root(parent, t)];
  std::vector<uint32_t> regions;
  for (uint32_t t = 0; t < triangles; ++t)
    if (root(parent, t) == t && regionSize[t] >= kMinPatchTriangles) regions.push_back(t);
  std::sort(regions.begin(), regions.end(), [&](uint32_t a, uint32_t b) {
    return regionSize[a] != regionSize[b] ? regionSize[a] > regionSize[b] : a < b;
  });
  if (regions.size() > kMaxPatches) regions.resize(kMaxPatches);

  PatchSplit split;
  split.count = std::max<uint32_t>(uint32_t(regions.size()), 1);
  // The largest region is patch 0; what is left (small regions) joins it.
  split.patchOfTriangle.assign(triangles, 0);
  for (uint32_t t = 0; t < triangles; ++t) {
    const auto found = std::find(regions.begin(), regions.end(), root(parent, t));
    if (found != regions.end()) split.patchOfTriangle[t] = uint32_t(found - regions.begin());
  }
  split.order.resize(triangles);
  std::iota(split.order.begin(), split.order.end(), 0u);
  std::stable_sort(split.order.begin(), split.order.end(), [&](uint32_t a, uint32_t b) {
    return split.patchOfTriangle[a] < split.patchOfTriangle[b];
  });
  split.firstTriangle.assign(split.count, 0);
  split.triangleCount.assign(split.count, 0);
  for (uint32_t t = 0; t < triangles; ++t) ++split.triangleCount[split.patchOfTriangle[t]];
  for (uint32_t k = 1; k < split.count; ++k)
    split.firstTriangle[k] = split.firstTriangle[k - 1] + split.triangleCount[k - 1];
  split.lower.assign(split.count, glm::vec3(std::numeric_limits<float>::max()));
  split.upper.assign(split.count, glm::vec3(std::numeric_limits<float>::lowest()));
  for (uint32_t t = 0; t < triangles; ++t) {
    const uint32_t k = split.patchOfTriangle[t];
    for (int c = 0; c < 3; ++c) {
      split.lower[k] = glm::min(split.lower[k], vertexPosition(positions, indices[3 * t + c]));
      split.upper[k] = glm::max(split.upper[k], vertexPosition(positions, indices[3 * t + c]));
    }
  }
  // Candidates: triangle centres spread evenly through each patch's list.
  split.candidates.assign(size_t(2) * kPatchCandidates * split.count, glm::vec4(0.0f));
  for (uint32_t k = 0; k < split.count; ++k) {
    for (uint32_t j = 0; j < kPatchCandidates; ++j) {
      const uint32_t n = split.triangleCount[k];
      const uint32_t t = split.order[split.firstTriangle[k] + uint32_t(uint64_t(j) * n / kPatchCandidates)];
      const uint32_t* i = indices + 3 * t;
      const glm::vec3 centre =
          (vertexPosition(positions, i[0]) + vertexPosition(positions, i[1]) + vertexPosition(positions, i[2])) / 3.0f;
      const glm::vec3 normal = glm::normalize(normals[i[0]] + normals[i[1]] + normals[i[2]]);
      split.candidates[2 * (k * kPatchCandidates + j)] = glm::vec4(centre, float(k));
      split.candidates[2 * (k * kPatchCandidates + j) + 1] = glm::vec4(normal, 0.0f);
    }
  }
  return split;
}

VkRect2D patchScreenRect(const glm::mat4& toPixels, const glm::vec3& lower, const glm::vec3& upper,
                         const VkRect2D& within) {
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? upper.x : lower.x, (corner & 2) ? upper.y : lower.y,
                      (corner & 4) ? upper.z : lower.z);
    const glm::vec4 clip = toPixels * glm::vec4(p, 1.0f);
    if (!(clip.w > 0.0f)) return within;
    lo = glm::min(lo, glm::vec2(clip) / clip.w);
    hi = glm::max(hi, glm::vec2(clip) / clip.w);
  }
  const glm::vec2 first(float(within.offset.x), float(within.offset.y));
  const glm::vec2 last = first + glm::vec2(float(within.extent.width), float(within.extent.height));
  const glm::vec2 x0 = glm::max(glm::floor(lo) - 1.0f, first), x1 = glm::min(glm::ceil(hi) + 1.0f, last);
  if (!(x1.x > x0.x && x1.y > x0.y)) return {{0, 0}, {0, 0}};
  return {{int32_t(x0.x), int32_t(x0.y)}, {uint32_t(x1.x - x0.x), uint32_t(x1.y - x0.y)}};
}

std::shared_ptr<ReflectorPatches> createPatches(SpecularContext_T& c, const SpecularMesh_T& mesh,
                                                const uint32_t* indices, const PatchSplit& split) {
  const VkDevice device = c.gpu.device;
  std::shared_ptr<ReflectorPatches> patches(new ReflectorPatches, [device](ReflectorPatches* p) {
    destroyPatches(device, *p);
    delete p;
  });
  patches->source = &mesh;
  patches->count = split.count;
  patches->firstTriangle = split.firstTriangle;
  patches->triangleCount = split.triangleCount;
  patches->lower = split.lower;
  patches->upper = split.upper;
  patches->pieces = split.pieces;
  patches->cpuCandidates = split.candidates;
  const uint32_t triangles = uint32_t(split.order.size());
  const VkDeviceSize indexBytes = VkDeviceSize(triangles) * 3 * sizeof(uint32_t);
  const VkDeviceSize candidateBytes = split.candidates.size() * sizeof(glm::vec4);
  const VkDeviceSize patchBytes = std::max<VkDeviceSize>(triangles, 1) * sizeof(uint32_t);
  allocating("the mesh reflector's patch buffers (" +
                   std::to_string(indexBytes + candidateBytes + patchBytes) + " bytes)",
               [&] {
                 constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
                 patches->indices = gpu::createBuffer(c.gpu, indexBytes, kStorage, gpu::MemoryDomain::Upload);
                 patches->candidates =
                     gpu::createBuffer(c.gpu, candidateBytes, kStorage, gpu::MemoryDomain::Upload);
                 patches->patchOfTriangle =
                     gpu::createBuffer(c.gpu, patchBytes, kStorage, gpu::MemoryDomain::Upload);
               });
  auto* sorted = static_cast<uint32_t*>(patches->indices.mapped);
  for (uint32_t j = 0; j < triangles; ++j)
    for (int k = 0; k < 3; ++k) sorted[3 * j + k] = indices[3 * split.order[j] + k] + mesh.desc.firstVertex;
  std::memcpy(patches->candidates.mapped, split.candidates.data(), candidateBytes);
  std::memset(patches->patchOfTriangle.mapped, 0, patchBytes);
  std::memcpy(patches->patchOfTriangle.mapped, split.patchOfTriangle.data(), triangles * sizeof(uint32_t));
  patches->sorted.owner = mesh.owner;
  patches->sorted.desc = mesh.desc;
  patches->sorted.desc.indexBuffer = patches->indices.buffer;
  patches->sorted.desc.indexOffset = 0;
  patches->sorted.desc.indexType = VK_INDEX_TYPE_UINT32;
  return patches;
}

void destroyPatches(VkDevice device, ReflectorPatches& p) {
  for (gpu::Buffer* b : {&p.indices, &p.candidates, &p.patchOfTriangle})
    if (b->buffer) gpu::destroyBuffer(device, *b);
  if (p.layers) vkDestroyImageView(device, p.layers, p.cube.source.callbacks);
  if (p.cube.image) gpu::destroyImage(device, p.cube);
  p.layers = VK_NULL_HANDLE;
}

}  // namespace spec::reflection::api

#pragma once
// A spec::scene::Scene on the GPU: one shared pair of vertex streams and one
// index buffer for every mesh, per-instance and per-material arrays, base
// colour textures and the lights. Built once; nothing in it changes per frame.
//
// Buffer layouts (std430, see shaders/shared/render_types.h), so compute
// passes such as the reflection solver can read the geometry directly:
// - positions:  vec4 per vertex, object space, w = 1, meshes one after another
//               (mesh m occupies [meshes[m].firstVertex, + vertexCount)).
// - attributes: VertexAttributes per vertex, same order as positions.
// - indices:    uint32 per index, triangle lists, ALREADY offset by the mesh's
//               firstVertex (global vertex numbers), counter-clockwise front.
// - instances:  InstanceData per scene instance (objectToWorld, normalToWorld,
//               material, mesh, firstVertex, vertexCount); the same array is
//               kept on the host in `instanceData`.
// A world-space vertex i of instance k is instances[k].objectToWorld *
// positions[instances[k].firstVertex + i].
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/render/scene_packing.h"
#include "engine/scene/scene.h"
#include "shared/render_types.h"
#include "shared/shading.h"

namespace spec::gpu {
struct Context;
}

namespace spec::render {

struct GpuScene {
  // Device-local. The streams have VERTEX/INDEX and STORAGE usage, so both
  // draws and compute shaders read them. An empty array still gets a 16-byte
  // buffer (Vulkan has no empty buffers) that nothing reads.
  gpu::Buffer positions;
  gpu::Buffer attributes;
  gpu::Buffer indices;
  gpu::Buffer instances;  // STORAGE, InstanceData per scene instance
  gpu::Buffer materials;  // STORAGE, MaterialData per scene material
  gpu::Buffer lights;     // STORAGE, LightData per scene light

  std::vector<MeshRange> meshes;                          // per scene mesh
  std::vector<gpu_shared::InstanceData> instanceData;     // per scene instance
  std::vector<gpu_shared::MaterialData> materialData;     // per scene material
  std::vector<gpu_shared::LightData> lightData;           // per scene light
  uint32_t vertexCount = 0;
  uint32_t indexCount = 0;

  // Base colour textures: R8G8B8A8_SRGB, one mip, in SHADER_READ_ONLY_OPTIMAL;
  // `white` (1x1) stands in for materials without one. Sampled bilinear with
  // repeat wrap and no mipmaps, as the reference samples them.
  std::vector<gpu::Image> textures;
  gpu::Image white;
  VkSampler textureSampler = VK_NULL_HANDLE;

  // World-space bounds of every instance's vertices (for shadow frusta), and
  // of each instance (for draw ordering).
  glm::vec3 boundsMin{0.0f};
  glm::vec3 boundsMax{0.0f};
  std::vector<WorldBounds> instanceBounds;
};

// Validates (see packScene) and uploads `scene`, submitting and waiting on
// `pool`. Throws spec::Error naming the bad element.
GpuScene uploadScene(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene);

void destroyGpuScene(VkDevice device, GpuScene& scene);

// The base colour texture view a material samples (`white` when it has none).
VkImageView baseColorView(const GpuScene& scene, uint32_t material);

// One descriptor set per material from `pool`, each with the material's base
// colour view and the scene's texture sampler at `binding` (a combined image
// sampler of `layout`), in material order.
std::vector<VkDescriptorSet> allocateBaseColorSets(VkDevice device, VkDescriptorPool pool,
                                                   VkDescriptorSetLayout layout, const GpuScene& scene,
                                                   uint32_t binding);

}  // namespace spec::render

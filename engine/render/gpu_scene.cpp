#include "engine/render/gpu_scene.h"

#include <algorithm>

#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/image_transfer.h"
#include "engine/gpu/sampler.h"

namespace spec::render {

namespace {

// A device-local buffer holding `items` (at least 16 bytes, as Vulkan has no
// empty buffers; for an empty array it stays unwritten, and shaders read
// nothing from it since their counts are 0).
template <typename T>
gpu::Buffer uploadArray(const gpu::Context& ctx, VkCommandPool pool, const std::vector<T>& items,
                        VkBufferUsageFlags usage) {
  const VkDeviceSize bytes = VkDeviceSize(items.size() * sizeof(T));
  gpu::Buffer buffer =
      gpu::createBuffer(ctx, std::max<VkDeviceSize>(bytes, 16), usage, gpu::MemoryDomain::DeviceLocal);
  if (bytes > 0) gpu::uploadToBuffer(ctx, pool, buffer, items.data(), bytes);
  return buffer;
}

gpu::Image uploadTexture(const gpu::Context& ctx, VkCommandPool pool, uint32_t width,
                         uint32_t height, const uint8_t* rgba8) {
  gpu::Image image = gpu::createImage2D(ctx, {width, height}, VK_FORMAT_R8G8B8A8_SRGB,
                                        VK_IMAGE_USAGE_SAMPLED_BIT);
  gpu::uploadImage(ctx, pool, image, rgba8, size_t(width) * height * 4,
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  return image;
}

}  // namespace

GpuScene uploadScene(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene) {
  PackedScene packed = packScene(scene);

  GpuScene gpuScene;
  constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  gpuScene.positions =
      uploadArray(ctx, pool, packed.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | storage);
  gpuScene.attributes =
      uploadArray(ctx, pool, packed.attributes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | storage);
  gpuScene.indices =
      uploadArray(ctx, pool, packed.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | storage);
  gpuScene.instances = uploadArray(ctx, pool, packed.instances, storage);
  gpuScene.materials = uploadArray(ctx, pool, packed.materials, storage);
  gpuScene.lights = uploadArray(ctx, pool, packed.lights, storage);

  gpuScene.vertexCount = uint32_t(packed.positions.size());
  gpuScene.indexCount = uint32_t(packed.indices.size());
  gpuScene.meshes = std::move(packed.meshes);
  gpuScene.instanceData = std::move(packed.instances);
  gpuScene.materialData = std::move(packed.materials);
  gpuScene.lightData = std::move(packed.lights);
  gpuScene.boundsMin = packed.boundsMin;
  gpuScene.boundsMax = packed.boundsMax;
  gpuScene.instanceBounds = std::move(packed.instanceBounds);

  for (const scene::Texture& texture : scene.textures)
    gpuScene.textures.push_back(
        uploadTexture(ctx, pool, texture.width, texture.height, texture.rgba8.data()));
  const uint8_t white[4] = {255, 255, 255, 255};
  gpuScene.white = uploadTexture(ctx, pool, 1, 1, white);

  // Bilinear, repeat, no mipmaps: exactly the reference's texture lookup.
  gpu::SamplerDesc sampler;
  sampler.filter = VK_FILTER_LINEAR;
  sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sampler.addressMode = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  sampler.maxLod = 0.0f;
  gpuScene.textureSampler = gpu::createSampler(ctx.device, sampler);
  return gpuScene;
}

void destroyGpuScene(VkDevice device, GpuScene& scene) {
  gpu::destroyBuffer(device, scene.positions);
  gpu::destroyBuffer(device, scene.attributes);
  gpu::destroyBuffer(device, scene.indices);
  gpu::destroyBuffer(device, scene.instances);
  gpu::destroyBuffer(device, scene.materials);
  gpu::destroyBuffer(device, scene.lights);
  for (gpu::Image& texture : scene.textures) gpu::destroyImage(device, texture);
  scene.textures.clear();
  gpu::destroyImage(device, scene.white);
  if (scene.textureSampler != VK_NULL_HANDLE) vkDestroySampler(device, scene.textureSampler, nullptr);
  scene.textureSampler = VK_NULL_HANDLE;
}

VkImageView baseColorView(const GpuScene& scene, uint32_t material) {
  const int32_t texture = scene.materialData.at(material).baseColorTexture;
  return texture >= 0 ? scene.textures[size_t(texture)].view : scene.white.view;
}

std::vector<VkDescriptorSet> allocateBaseColorSets(VkDevice device, VkDescriptorPool pool,
                                                   VkDescriptorSetLayout layout, const GpuScene& scene,
                                                   uint32_t binding) {
  std::vector<VkDescriptorSet> sets;
  for (uint32_t m = 0; m < uint32_t(scene.materialData.size()); ++m) {
    VkDescriptorSet set = gpu::allocateDescriptorSet(device, pool, layout);
    gpu::DescriptorWriter(set)
        .image(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, baseColorView(scene, m),
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, scene.textureSampler)
        .update(device);
    sets.push_back(set);
  }
  return sets;
}

}  // namespace spec::render

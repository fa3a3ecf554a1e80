#include "tests/api/api_memory_host.h"

#include <cstring>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/barriers.h"
#include "engine/gpu/commands.h"

namespace spec::api_test {
namespace {

void store(const glm::mat4& m, float out[16]) { std::memcpy(out, glm::value_ptr(m), 16 * sizeof(float)); }

// The targets as the host's opaque pass would leave them: colour cleared and
// an attachment, ids cleared to kMaskId and sampled. Later frames wait for the
// module's last use of both.
void prepareTargets(VkCommandBuffer cmd, MemoryHost& host) {
  const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  const gpu::ImageUse colorBefore = host.targetsUsed ? gpu::image_use::ColorAttachment
                                                     : gpu::image_use::Undefined;
  const gpu::ImageUse idsBefore = host.targetsUsed ? gpu::image_use::FragmentSampled
                                                   : gpu::image_use::Undefined;
  const gpu::ImageUse clear = gpu::image_use::TransferDestination;
  const VkImageMemoryBarrier2 toClear[] = {
      gpu::makeImageBarrier(host.color.image, VK_IMAGE_ASPECT_COLOR_BIT, colorBefore.layout,
                            clear.layout, colorBefore.stage, colorBefore.access, clear.stage,
                            clear.access),
      gpu::makeImageBarrier(host.ids.image, VK_IMAGE_ASPECT_COLOR_BIT, idsBefore.layout,
                            clear.layout, idsBefore.stage, idsBefore.access, clear.stage,
                            clear.access)};
  gpu::pipelineBarrier(cmd, {}, toClear);
  const VkClearColorValue black{};
  VkClearColorValue id{};
  id.uint32[0] = kMaskId;
  vkCmdClearColorImage(cmd, host.color.image, clear.layout, &black, 1, &range);
  vkCmdClearColorImage(cmd, host.ids.image, clear.layout, &id, 1, &range);
  const gpu::ImageUse color = gpu::image_use::ColorAttachment;
  const gpu::ImageUse sampled = gpu::image_use::FragmentSampled;
  const VkImageMemoryBarrier2 toUse[] = {
      gpu::makeImageBarrier(host.color.image, VK_IMAGE_ASPECT_COLOR_BIT, clear.layout,
                            color.layout, clear.stage, clear.access, color.stage, color.access),
      gpu::makeImageBarrier(host.ids.image, VK_IMAGE_ASPECT_COLOR_BIT, clear.layout,
                            sampled.layout, clear.stage, clear.access, sampled.stage,
                            sampled.access)};
  gpu::pipelineBarrier(cmd, {}, toUse);
}

}  // namespace

MemoryHost createMemoryHost(const gpu::Context& ctx, uint32_t gridSize) {
  MemoryHost host;
  host.vertexCount = gridSize * gridSize;
  std::vector<float> vertices;
  for (uint32_t y = 0; y < gridSize; ++y)
    for (uint32_t x = 0; x < gridSize; ++x) {
      const float u = float(x) / float(gridSize - 1) - 0.5f, v = float(y) / float(gridSize - 1) - 0.5f;
      vertices.insert(vertices.end(), {u, v, 0.0f, 0.0f, 0.0f, 1.0f});
    }
  std::vector<uint32_t> indices;
  for (uint32_t y = 0; y + 1 < gridSize; ++y)
    for (uint32_t x = 0; x + 1 < gridSize; ++x) {
      const uint32_t i = y * gridSize + x;
      indices.insert(indices.end(), {i, i + 1, i + gridSize, i + 1, i + gridSize + 1, i + gridSize});
    }
  host.indexCount = uint32_t(indices.size());
  host.vertices = gpu::createBuffer(ctx, vertices.size() * sizeof(float),
                                    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
  std::memcpy(host.vertices.mapped, vertices.data(), vertices.size() * sizeof(float));
  host.indices = gpu::createBuffer(ctx, indices.size() * sizeof(uint32_t),
                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
  std::memcpy(host.indices.mapped, indices.data(), indices.size() * sizeof(uint32_t));
  host.color = gpu::createImage2D(ctx, kMemoryHostExtent, VK_FORMAT_R16G16B16A16_SFLOAT,
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  host.ids = gpu::createImage2D(ctx, kMemoryHostExtent, VK_FORMAT_R32_UINT, VK_IMAGE_USAGE_SAMPLED_BIT);
  return host;
}

void destroyMemoryHost(VkDevice device, MemoryHost& host) {
  gpu::destroyBuffer(device, host.vertices);
  gpu::destroyBuffer(device, host.indices);
  gpu::destroyImage(device, host.color);
  gpu::destroyImage(device, host.ids);
}

SpecularMeshDesc gridMeshDesc(const MemoryHost& host) {
  SpecularMeshDesc d{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(SpecularMeshDesc)};
  d.vertexCount = host.vertexCount;
  d.positions = {host.vertices.buffer, 0, 24, VK_FORMAT_R32G32B32_SFLOAT};
  d.normals = {host.vertices.buffer, 12, 24, VK_FORMAT_R32G32B32_SFLOAT};
  d.indexBuffer = host.indices.buffer;
  d.indexType = VK_INDEX_TYPE_UINT32;
  d.indexCount = host.indexCount;
  return d;
}

SpecularReflectorShapeDesc sphereShapeDesc() {
  SpecularReflectorShapeDesc d{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                               sizeof(SpecularReflectorShapeDesc)};
  d.kind = SPECULAR_REFLECTOR_SPHERE;
  d.radii[0] = 0.5f;
  return d;
}

MemoryFrame memoryFrame(const MemoryHost& host, SpecularMesh mesh, SpecularReflectorShape shape,
                        uint32_t instances, uint32_t reflectors, uint32_t frameSlot) {
  MemoryFrame frame;
  SpecularMaterial rough{};
  rough.baseColor[0] = rough.baseColor[1] = rough.baseColor[2] = 0.8f;
  rough.roughness = 0.5f;
  for (uint32_t i = 0; i < instances; ++i) {
    SpecularInstance& instance = frame.instances.emplace_back();
    instance.mesh = mesh;
    store(glm::translate(glm::mat4(1.0f), glm::vec3(0.01f * float(i % 50), 0.0f, 1.0f)),
          instance.objectToWorld);
    instance.material = rough;
  }
  SpecularMaterial mirror{};
  mirror.baseColor[0] = mirror.baseColor[1] = mirror.baseColor[2] = 1.0f;
  mirror.metallic = 1.0f;
  for (uint32_t r = 0; r < reflectors; ++r) {
    SpecularReflector& reflector = frame.reflectors.emplace_back();
    reflector.shape = shape;
    reflector.mesh = mesh;
    store(glm::translate(glm::mat4(1.0f), glm::vec3(0.1f * float(r) - 0.5f, 0.0f, 0.0f)),
          reflector.objectToWorld);
    reflector.material = mirror;
    reflector.instance = UINT32_MAX;
    reflector.maskId = kMaskId;
  }
  SpecularFrameDesc& d = frame.desc;
  d.frameSlot = frameSlot;
  store(glm::lookAt(glm::vec3(0.0f, 0.0f, 4.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
        d.view);
  glm::mat4 projection = glm::perspectiveRH_ZO(glm::radians(45.0f), 1.0f, 0.1f, 100.0f);
  projection[1][1] = -projection[1][1];  // Vulkan's y down
  store(projection, d.projection);
  d.extent = kMemoryHostExtent;
  d.colorImage = host.color.image;
  d.colorView = host.color.view;
  d.maskView = host.ids.view;
  d.maskLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  d.instances = frame.instances.data();
  d.instanceCount = instances;
  d.reflectors = frame.reflectors.data();
  d.reflectorCount = reflectors;
  return frame;
}

SpecularResult recordMemoryFrame(const gpu::Context& ctx, VkCommandPool pool, MemoryHost& host,
                                 SpecularContext context, MemoryFrame& frame,
                                 SpecularFrameStats* stats) {
  SpecularResult result = SPECULAR_SUCCESS;
  gpu::submitAndWait(ctx, pool, [&](VkCommandBuffer cmd) {
    prepareTargets(cmd, host);
    host.targetsUsed = true;
    result = specularRecordFrame(context, cmd, &frame.desc, stats);
  });
  return result;
}

}  // namespace spec::api_test

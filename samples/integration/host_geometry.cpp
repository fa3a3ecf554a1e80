#include "samples/integration/host_geometry.h"

#include <stdexcept>

namespace spec::integration {
namespace {

// Copies every mesh into the mapped buffers in the host's layout.
void fillHostGeometry(const scene::Scene& scene, HostGeometry& geometry) {
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const scene::Mesh& mesh = scene.meshes[m];
    auto* vertices = reinterpret_cast<HostVertex*>(static_cast<char*>(geometry.vertices.mapped) +
                                                   geometry.meshes[m].vertexOffset);
    for (const scene::Vertex& v : mesh.vertices) *vertices++ = {v.normal, v.position};
    auto* indices = reinterpret_cast<uint16_t*>(static_cast<char*>(geometry.indices.mapped) +
                                                geometry.meshes[m].indexOffset);
    for (uint32_t index : mesh.indices) {
      if (index >= mesh.vertices.size())
        throw std::runtime_error("mesh '" + mesh.name + "': index out of range");
      *indices++ = uint16_t(index);
    }
  }
}

}  // namespace

HostGeometry uploadHostGeometry(const HostVulkan& vk, const scene::Scene& scene,
                                VkBufferUsageFlags extraUsage) {
  HostGeometry geometry;
  VkDeviceSize vertexBytes = 0, indexBytes = 0;
  for (const scene::Mesh& mesh : scene.meshes) {
    if (mesh.vertices.size() > 65536)
      throw std::runtime_error("mesh '" + mesh.name + "': more vertices than 16-bit indices reach");
    HostMeshRange range;
    range.vertexOffset = vertexBytes;
    range.vertexCount = uint32_t(mesh.vertices.size());
    range.indexOffset = indexBytes;
    range.indexCount = uint32_t(mesh.indices.size());
    geometry.meshes.push_back(range);
    vertexBytes += mesh.vertices.size() * sizeof(HostVertex);
    // Each mesh's indices start 4-byte aligned (16-bit indices, even counts padded).
    indexBytes += (mesh.indices.size() * sizeof(uint16_t) + 3) & ~VkDeviceSize(3);
  }
  geometry.vertices = createHostBuffer(
      vk, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | extraUsage, false);
  geometry.indices =
      createHostBuffer(vk, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | extraUsage, false);
  try {
    fillHostGeometry(scene, geometry);
  } catch (...) {
    destroyHostGeometry(vk.device, geometry);
    throw;
  }
  return geometry;
}

void destroyHostGeometry(VkDevice device, HostGeometry& geometry) {
  destroyHostBuffer(device, geometry.vertices);
  destroyHostBuffer(device, geometry.indices);
  geometry.meshes.clear();
}

}  // namespace spec::integration

#pragma once
// The host's geometry in its own layout: every mesh of a scene packed into one
// vertex buffer (HostVertex: normal, then position, 24 bytes) and one index
// buffer of 16-bit indices, as a host engine keeps its meshes. The reflection
// module reads these buffers where they are.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "samples/integration/host_memory.h"

namespace spec::integration {

struct HostVertex {
  glm::vec3 normal;
  glm::vec3 position;
};

struct HostMeshRange {
  VkDeviceSize vertexOffset = 0;  // bytes into the vertex buffer
  uint32_t vertexCount = 0;
  VkDeviceSize indexOffset = 0;   // bytes into the index buffer
  uint32_t indexCount = 0;
};

struct HostGeometry {
  HostBuffer vertices;
  HostBuffer indices;
  std::vector<HostMeshRange> meshes;  // one per scene mesh, same order
};

// Usage flags the buffers get on top of vertex and index use (what the module
// asks of buffers it reads).
HostGeometry uploadHostGeometry(const HostVulkan& vk, const scene::Scene& scene,
                                VkBufferUsageFlags extraUsage);
void destroyHostGeometry(VkDevice device, HostGeometry& geometry);

}  // namespace spec::integration

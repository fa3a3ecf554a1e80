#include "reflection/api/host_instance.h"

#include <glm/gtc/type_ptr.hpp>

namespace spec::reflection::api {

gpu_shared::HostInstance drawEntry(const SpecularMesh_T& mesh, const glm::mat4& objectToWorld,
                                   const SpecularMaterial& material, uint32_t resultBase,
                                   uint32_t compactedFirst) {
  const SpecularMeshDesc& d = mesh.desc;
  gpu_shared::HostInstance h{};
  h.objectToWorld = objectToWorld;
  h.normalToWorld = glm::mat4(glm::transpose(glm::inverse(glm::mat3(objectToWorld))));
  h.baseColor = glm::vec4(glm::make_vec3(material.baseColor), 1.0f);
  h.emissive = glm::vec4(glm::make_vec3(material.emissive), 0.0f);
  h.metallic = material.metallic;
  h.roughness = material.roughness;
  h.resultBase = resultBase;
  h.firstVertex = d.firstVertex;
  h.positionOffset = uint32_t(d.positions.offset / 4);
  h.positionStride = d.positions.stride / 4;
  h.normalOffset = uint32_t(d.normals.offset / 4);
  h.normalStride = d.normals.stride / 4;
  h.hasUv = d.uvs.buffer ? 1u : 0u;
  h.uvOffset = d.uvs.buffer ? uint32_t(d.uvs.offset / 4) : 0u;
  h.uvStride = d.uvs.buffer ? d.uvs.stride / 4 : 0u;
  h.indexOffset = uint32_t(d.indexOffset / 4);
  h.index16 = d.indexType == VK_INDEX_TYPE_UINT16 ? 1u : 0u;
  h.triangleCount = d.indexCount / 3;
  h.compactedFirst = compactedFirst;
  return h;
}

}  // namespace spec::reflection::api

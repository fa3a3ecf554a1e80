// Reading a host mesh from its own buffers (set 0) as 32-bit words, for every
// host-API shader that needs geometry. GLSL only; include after
// shared/host_api.h.
#ifndef SPECULAR_HOST_GEOMETRY_GLSL
#define SPECULAR_HOST_GEOMETRY_GLSL

layout(std430, set = 0, binding = SPEC_HOST_MESH_POSITIONS) readonly buffer MeshPositions {
  float meshPositions[];
};
layout(std430, set = 0, binding = SPEC_HOST_MESH_NORMALS) readonly buffer MeshNormals {
  float meshNormals[];
};
layout(std430, set = 0, binding = SPEC_HOST_MESH_UVS) readonly buffer MeshUvs { float meshUvs[]; };
layout(std430, set = 0, binding = SPEC_HOST_MESH_INDICES) readonly buffer MeshIndices {
  uint meshIndices[];
};

vec3 hostPosition(HostInstance instance, uint vertex) {
  uint w = instance.positionOffset + vertex * instance.positionStride;
  return vec3(meshPositions[w], meshPositions[w + 1u], meshPositions[w + 2u]);
}

vec3 hostNormal(HostInstance instance, uint vertex) {
  uint w = instance.normalOffset + vertex * instance.normalStride;
  return vec3(meshNormals[w], meshNormals[w + 1u], meshNormals[w + 2u]);
}

vec2 hostUv(HostInstance instance, uint vertex) {
  if (instance.hasUv == 0u) return vec2(0.0);
  uint w = instance.uvOffset + vertex * instance.uvStride;
  return vec2(meshUvs[w], meshUvs[w + 1u]);
}

// The index value at position i of the mesh's index list.
uint hostIndex(HostInstance instance, uint i) {
  if (instance.index16 == 0u) return meshIndices[instance.indexOffset + i];
  uint word = meshIndices[instance.indexOffset + (i >> 1u)];
  return (i & 1u) == 0u ? (word & 0xFFFFu) : (word >> 16u);
}

#endif

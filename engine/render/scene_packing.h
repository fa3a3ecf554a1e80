#pragma once
// The CPU half of the scene upload: checks a scene::Scene and packs it into
// the arrays the GPU buffers hold (layouts in shaders/shared/render_types.h).
// No Vulkan, so it is tested without a device.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "shared/render_types.h"
#include "shared/shading.h"

namespace spec::render {

struct MeshRange {
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  // Every edge shared by exactly two triangles of opposite winding (positions
  // welded): drawn with back-face culling. Open meshes (planes, cards) are
  // drawn two-sided.
  bool closed = false;
};

// An axis-aligned box; lo > hi for an instance of an empty mesh.
struct WorldBounds {
  glm::vec3 lo{0.0f};
  glm::vec3 hi{0.0f};
};

struct PackedScene {
  std::vector<glm::vec4> positions;  // object space, w = 1
  std::vector<gpu_shared::VertexAttributes> attributes;
  std::vector<uint32_t> indices;  // global vertex numbers
  std::vector<MeshRange> meshes;
  std::vector<gpu_shared::InstanceData> instances;
  std::vector<gpu_shared::MaterialData> materials;
  std::vector<gpu_shared::LightData> lights;
  glm::vec3 boundsMin{0.0f};  // world space, over every instance
  glm::vec3 boundsMax{0.0f};
  std::vector<WorldBounds> instanceBounds;  // per instance, world space
};

// Throws spec::Error ("instance 2 'floor': mesh 7 out of range (3 meshes)")
// for out-of-range mesh, material or texture indices, non-finite vertices,
// transforms, material factors or light values, singular transforms, index
// counts that are not a multiple of 3, indices past a mesh's vertices, or
// more than 2^32 - 1 vertices or indices in all.
PackedScene packScene(const scene::Scene& scene);

// Whether every edge is shared by exactly two triangles with opposite
// orientation, after welding vertices with identical positions (so uv seams
// do not open a mesh). Triangles with two welded corners (no area) are left
// out; a closed mesh whose faces point inwards (negative enclosed volume)
// counts as open, so that culling never hides its visible side.
bool isClosedMesh(const scene::Mesh& mesh);

}  // namespace spec::render

#pragma once
// A minimal host of the public API for the memory and loading tests: a grid
// mesh in its own interleaved vertex buffer, drawn as many instances, sphere
// reflectors that use the same grid as their drawn mesh, an RGBA16F colour
// target and an R32_UINT id image cleared to the reflectors' mask id, so that
// every pixel is a reflector pixel. Pictures are not checked here: the tests
// count what the module allocates and how it fails.
#include <cstdint>
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "specular/reflections.h"

namespace spec::api_test {

struct MemoryHost {
  gpu::Buffer vertices;  // float3 position, float3 normal (stride 24)
  gpu::Buffer indices;   // uint32 triangle list
  uint32_t vertexCount = 0;
  uint32_t indexCount = 0;
  gpu::Image color;  // RGBA16F
  gpu::Image ids;    // R32_UINT, cleared to kMaskId
  bool targetsUsed = false;  // a frame was recorded: the targets' last use is the module's
};

inline constexpr uint32_t kMaskId = 7;
inline constexpr VkExtent2D kMemoryHostExtent{32, 32};

// `gridSize` x `gridSize` vertices.
MemoryHost createMemoryHost(const gpu::Context& ctx, uint32_t gridSize);
void destroyMemoryHost(VkDevice device, MemoryHost& host);

// The mesh description of the host's grid.
SpecularMeshDesc gridMeshDesc(const MemoryHost& host);

// A unit sphere reflector shape at the origin.
SpecularReflectorShapeDesc sphereShapeDesc();

struct MemoryFrame {
  std::vector<SpecularInstance> instances;
  std::vector<SpecularReflector> reflectors;
  SpecularFrameDesc desc{SPECULAR_STRUCT_TYPE_FRAME_DESC, sizeof(SpecularFrameDesc)};
};

// `instances` grids spread in front of the camera and `reflectors` spheres
// along the x axis, all on screen, in `frameSlot`.
MemoryFrame memoryFrame(const MemoryHost& host, SpecularMesh mesh, SpecularReflectorShape shape,
                        uint32_t instances, uint32_t reflectors, uint32_t frameSlot);

// Records the targets' clears, the module's frame and submits it, waiting for
// it; returns specularRecordFrame's result (the clears are submitted either way).
SpecularResult recordMemoryFrame(const gpu::Context& ctx, VkCommandPool pool, MemoryHost& host,
                                 SpecularContext context, MemoryFrame& frame,
                                 SpecularFrameStats* stats);

}  // namespace spec::api_test

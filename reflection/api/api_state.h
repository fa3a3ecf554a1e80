#pragma once
// The objects behind the public handles of include/specular/reflections.h.
// Internal to reflection/api.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/memory_pool.h"
#include "reflection/solver/reflector_model.h"
#include "reflection/solver/solver_options.h"
#include "reflection/solver/solver_pass.h"
#include "specular/reflections.h"

struct SpecularMesh_T {
  SpecularContext owner = nullptr;
  SpecularMeshDesc desc{};
  bool destroyed = false;  // by the host; released later (see Deferred)
};

struct SpecularReflectorShape_T {
  SpecularContext owner = nullptr;
  SpecularReflectorKind kind = SPECULAR_REFLECTOR_SPHERE;
  spec::reflection::ReflectorModel model;  // in the reflector's own space
  spec::reflection::Ellipsoid ellipsoid;   // SPHERE, ELLIPSOID: own space
  glm::vec3 origin{0.0f};                  // O, own space
  spec::reflection::MirrorSide side = spec::reflection::MirrorSide::Outside;
  glm::vec3 boundsCenter{0.0f};            // own space: a sphere holding the surface
  float boundsRadius = 0.0f;
  spec::reflection::GpuReflectorCubeMap cube;  // MESH only
  bool destroyed = false;
};

namespace spec::reflection::api {

// An object the host destroyed, released once every frame slot has been
// recorded again (each slot's reuse proves its previous frame finished).
struct Deferred {
  uint32_t pendingSlots = 0;  // bit s: slot s not yet recorded since
  std::function<void()> release;
};

// What the slot's last solve of a reflector was made from (temporal_reuse.h):
// its `local` and `results` hold the positions and answers of these inputs.
struct SolvedInputs {
  bool valid = false;
  VkBuffer local = VK_NULL_HANDLE;    // the buffers then (growing replaces them)
  VkBuffer results = VK_NULL_HANDLE;
  SpecularReflectorShape shape = nullptr;
  glm::mat4 reflectorToWorld{1.0f};
  std::vector<const SpecularMesh_T*> meshes;  // per instance: the vertex numbering
  std::vector<glm::mat4> objectToWorld;       // per instance
  gpu_shared::SolverParams params{};          // eye, view scale, shape (flags cleared)
};

// What one reflector needs in one frame slot (grown, never shrunk).
struct SlotReflector {
  gpu::Buffer local;      // vec4 per world vertex, the reflector's own space
  gpu::Buffer results;    // SolverResult per world vertex
  gpu::Buffer commands;   // VkDrawIndexedIndirectCommand per instance
  gpu::Buffer compacted;  // uint32 per index of every instance
  SolvedInputs solved;
};

struct FrameSlot {
  VkExtent2D extent{0, 0};
  gpu::Image reflection;    // RGBA32F reflected radiance
  gpu::Image depthStencil;  // the module's own depth + stencil
  gpu::Image backDepth;     // D32, the reflector's back faces
  gpu::Buffer instances;    // HostInstance[] (Upload)
  gpu::Buffer lights;       // LightData[] (Upload)
  gpu::Buffer lightShadows; // LightShadow[] (Upload)
  gpu::Buffer shadowMatrices;  // mat4[] (Upload)
  gpu::Buffer initialCommands;  // VkDrawIndexedIndirectCommand[] (Upload)
  std::vector<SlotReflector> reflectors;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  uint32_t poolReflectors = 0;  // the pool holds sets for this many reflectors,
  uint32_t poolMeshes = 0;      // meshes
  uint32_t poolTextures = 0;    // and texture views
  // Of the last frame recorded in this slot (specularCmdCopySolverResults).
  uint32_t worldVertexCount = 0;
  std::vector<bool> onScreen;
  bool recorded = false;
};

struct Pipelines {
  VkDescriptorSetLayout meshSet = VK_NULL_HANDLE;
  VkDescriptorSetLayout computeSet = VK_NULL_HANDLE;
  VkDescriptorSetLayout drawSet = VK_NULL_HANDLE;
  VkDescriptorSetLayout textureSet = VK_NULL_HANDLE;
  VkPipelineLayout computeLayout = VK_NULL_HANDLE;
  VkPipelineLayout drawLayout = VK_NULL_HANDLE;
  VkPipeline transform = VK_NULL_HANDLE;
  VkPipeline resultsToWorld = VK_NULL_HANDLE;
  VkPipeline compact = VK_NULL_HANDLE;
  std::array<VkPipeline, 2> backFaces{};  // [mirrored]
  VkPipeline mask = VK_NULL_HANDLE;
  VkPipeline reflected = VK_NULL_HANDLE;
  VkPipeline compositeDepth = VK_NULL_HANDLE;  // the reflector's depth for the composite
  VkPipeline composite = VK_NULL_HANDLE;
  VkDescriptorSetLayout cubeBuildSet = VK_NULL_HANDLE;
  VkPipelineLayout cubeBuildLayout = VK_NULL_HANDLE;
  VkPipeline cubeBuild = VK_NULL_HANDLE;
  const VkAllocationCallbacks* callbacks = nullptr;  // the host's, for every object above
};

}  // namespace spec::reflection::api

struct SpecularContext_T {
  SpecularContextDesc desc{};
  // Every buffer and image of the context is a range of its blocks (gpu.memoryPool).
  std::unique_ptr<spec::gpu::MemoryPool> memoryPool;
  spec::gpu::Context gpu;  // the host's handles, not owned
  spec::reflection::SolverOptions solver;
  VkFormat depthStencilFormat = VK_FORMAT_UNDEFINED;
  spec::reflection::SolverPass solverPass;
  spec::reflection::api::Pipelines pipelines;
  VkSampler pointSampler = VK_NULL_HANDLE;
  VkSampler shadowSampler = VK_NULL_HANDLE;  // comparison, linear
  spec::gpu::Image white;          // 1x1 base colour stand-in
  spec::gpu::Image noShadows;      // 1x1 depth stand-in for absent shadow maps
  VkImageView noShadowsArrayView = VK_NULL_HANDLE;  // its 2D-array view
  bool standInsCleared = false;    // recorded into the first frame
  std::vector<spec::reflection::api::FrameSlot> slots;
  std::vector<std::unique_ptr<SpecularMesh_T>> meshes;
  std::vector<std::unique_ptr<SpecularReflectorShape_T>> shapes;
  std::vector<spec::reflection::api::Deferred> deferred;
  // What GPU work recorded outside a frame (a cube-map build) still uses,
  // released with the slot of the next recorded frame (the host submits that
  // work before or with it), then when that slot is recorded again.
  std::vector<std::function<void()>> pendingReleases;
  std::vector<std::vector<std::function<void()>>> slotReleases;  // per slot
};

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

namespace spec::reflection::api {
struct ReflectorPatches;  // reflector_patches.h
struct PatchPipelines;    // patch_pass.h
}  // namespace spec::reflection::api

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
  // MESH with SpecularContextDesc::severalReflections, when not convex: its
  // patches (reflector_patches.h); null otherwise.
  std::shared_ptr<spec::reflection::api::ReflectorPatches> patches;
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

// A sphere reflector's environment map of its distant instances in one
// frame slot (distant_envmap.h), captured again only when what it shows changed.
struct DistantCapture {
  gpu::Image cube;   // kReflectionFormat faces, sampled by the environment draw
  gpu::Image depth;  // D32, one face, cleared for each face in turn
  std::array<VkImageView, 6> faceViews{};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;  // the cube
  uint32_t faceSize = 0;
  bool valid = false;         // the cube holds the capture of `key`
  std::vector<uint8_t> key;   // every input of that capture, as bytes
  uint32_t captures = 0;      // captures recorded so far (tests)
};

// What one reflector needs in one frame slot (grown, never shrunk).
struct SlotReflector {
  gpu::Buffer local;      // vec4 per world vertex, the reflector's own space
  gpu::Buffer results;    // SolverResult per world vertex
  gpu::Buffer commands;   // VkDrawIndexedIndirectCommand per instance
  gpu::Buffer compacted;  // uint32 per index of every instance
  gpu::Buffer edgeVertices;  // HostEdgeVertex per edge slot of every instance
  gpu::Buffer edgeDraws;     // VkDrawIndirectCommand per instance
  gpu::Buffer edgeParams;    // HostEdgeParams (Upload)
  gpu::Buffer edgeWork;      // uint32 per triangle of every instance: those the edge pass works on
  gpu::Buffer edgeDispatch;  // uvec4 per instance: VkDispatchIndirectCommand and the count
  gpu::Buffer edgeStats;     // SpecularEdgeStats of the last frame
  SolvedInputs solved;
  DistantCapture distant;
};

// The module's own shadow maps in one slot (SpecularContextDesc::
// ownShadowMapSize): a D32 array, one layer per planned shadow layer.
struct OwnShadowMaps {
  gpu::Image depth;                    // view: the 2D-array view, for sampling
  std::vector<VkImageView> layerViews;  // per-layer attachments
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
  gpu::Buffer initialEdgeDraws;  // VkDrawIndirectCommand[] (Upload)
  gpu::Buffer initialEdgeDispatch;  // uvec4[] (Upload)
  std::vector<SlotReflector> reflectors;
  OwnShadowMaps ownShadows;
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

// The depth-only pipeline of the module's own shadow pass (null when off).
struct OwnShadowPass {
  VkDescriptorSetLayout instancesSet = VK_NULL_HANDLE;  // the slot's HostInstance[]
  VkPipelineLayout layout = VK_NULL_HANDLE;              // mesh set, instances set
  VkPipeline pipeline = VK_NULL_HANDLE;
};

// The edge pass (edge_pass.h): layouts made with the context, pipelines made
// when a frame first needs them.
struct EdgePipelines {
  VkDescriptorSetLayout set = VK_NULL_HANDLE;          // set 1 of the pass
  VkDescriptorSetLayout cubeSet = VK_NULL_HANDLE;      // set 2: a mesh reflector's cube map (and patch cube)
  VkDescriptorSetLayout drawVertices = VK_NULL_HANDLE; // set 3 of the extra draw
  VkPipelineLayout computeLayout = VK_NULL_HANDLE;
  VkPipelineLayout drawLayout = VK_NULL_HANDLE;
  VkPipeline classify = VK_NULL_HANDLE;
  VkPipeline compute[3][2] = {};  // [SPEC_REFLECTOR_*][SPEC_MIRROR_*]
  VkPipeline patchCompute[2] = {};  // a split mesh reflector's patch: [SPEC_MIRROR_*]
  VkPipeline draw = VK_NULL_HANDLE;
  const VkAllocationCallbacks* callbacks = nullptr;
};

// The distant instances' capture and environment draw (distant_envmap.h),
// made when a frame first needs them.
struct DistantPipelines {
  VkDescriptorSetLayout cubeSet = VK_NULL_HANDLE;  // set 3 of the environment draw
  VkPipelineLayout envLayout = VK_NULL_HANDLE;
  VkPipeline capture = VK_NULL_HANDLE;
  VkPipeline env = VK_NULL_HANDLE;
  VkSampler sampler = VK_NULL_HANDLE;
  const VkAllocationCallbacks* callbacks = nullptr;
};

// SpecularContextDesc's edge settings with their defaults filled in.
struct EdgeOptions {
  SpecularEdges mode = SPECULAR_EDGES_CLIP_AND_REFINE;
  uint32_t refineLevels = 3;
  float refinePixels = 0.5f;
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
  spec::reflection::api::OwnShadowPass ownShadowPass;
  spec::reflection::api::EdgeOptions edges;
  spec::reflection::api::EdgePipelines edgePipelines;
  spec::reflection::api::DistantPipelines distantPipelines;
  std::shared_ptr<spec::reflection::api::PatchPipelines> patchPipelines;  // made on first use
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

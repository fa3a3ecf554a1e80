#pragma once
// The solver as a compute pass: one invocation per scene vertex, reading a
// storage buffer of world positions (vec4, xyz) and writing one SolverResult
// per vertex, recorded into a command buffer the caller owns, so a frame runs
// it with no CPU round trip. Two pipelines: closed-form reflectors (no
// texture) and the cube map of r and grad r, each specialized per kind.
//
// Synchronization is the caller's: before recordSolve, the writes to the
// vertex buffer (and the cube map upload) must be visible to COMPUTE_SHADER
// reads; afterwards, make the results' SHADER_STORAGE_WRITE visible to their
// consumer (solveResultsBarrier does it for a vertex-shader or transfer read).
#include <cstdint>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/image.h"
#include "shared/solver_types.h"

namespace spec::gpu {
struct Context;
}

namespace spec::reflection {

struct ReflectorCubeMap;

// One pipeline per (solver, reflector evaluation, mirror side): the kinds are
// specialization constants, so each variant carries only its own code. A
// concave analytic mirror's second reflection (SPEC_SOLVER_SECOND_IMAGE in
// SolverParams::flags, shared/solver_second.h) has its own two variants: each
// vertex's result holds its first reflection before that solve and its second
// after it.
struct SolverPass {
  VkDescriptorSetLayout analyticSetLayout = VK_NULL_HANDLE;  // bindings 0, 1
  VkDescriptorSetLayout cubeMapSetLayout = VK_NULL_HANDLE;   // bindings 0, 1, 2
  VkPipelineLayout analyticLayout = VK_NULL_HANDLE;
  VkPipelineLayout cubeMapLayout = VK_NULL_HANDLE;
  // [solver SPEC_SOLVER_*][reflector SPEC_REFLECTOR_*][side SPEC_MIRROR_*]
  VkPipeline pipelines[2][3][2] = {};
  VkPipeline secondImage[2] = {};  // [SPEC_REFLECTOR_SPHERE, SPEC_REFLECTOR_ELLIPSOID]
  uint32_t maxGroupsPerDispatch = 0;
  const VkAllocationCallbacks* callbacks = nullptr;  // the context's, for every object above
  VkPipelineCache cache = VK_NULL_HANDLE;            // the host's, for pipelines compiled later
};

// `compileAll`: every variant now (about 5-11 ms each on lavapipe); false:
// none until prepareSolverPipeline asks for one (a frame uses one or two of
// the fourteen). Its pipelines are created through `cache` (a host's, or none).
SolverPass createSolverPass(const gpu::Context& ctx, bool compileAll = true, VkPipelineCache cache = VK_NULL_HANDLE);
void destroySolverPass(VkDevice device, SolverPass& pass);

// Compiles the variant `params` selects when the pass lacks it. Throws
// spec::Error for unknown kinds, or a second image asked of a cube map or a
// convex mirror. Calls for different variants may run at once
// (each writes its own slot).
void prepareSolverPipeline(VkDevice device, SolverPass& pass, const gpu_shared::SolverParams& params);

// Whether the variant `params` selects is compiled. Throws spec::Error for unknown kinds.
bool hasSolverPipeline(const SolverPass& pass, const gpu_shared::SolverParams& params);

// The reflector's cube map on the GPU: RGBA32F, linear filtering, clamped. Its
// sampler is created with the image's allocation callbacks.
struct GpuReflectorCubeMap {
  gpu::Image image;
  VkSampler sampler = VK_NULL_HANDLE;
};

// Uploads and leaves the image in SHADER_READ_ONLY_OPTIMAL, visible to later commands.
GpuReflectorCubeMap uploadReflectorCubeMap(const gpu::Context& ctx, VkCommandPool pool,
                                           const ReflectorCubeMap& cube);
void destroyReflectorCubeMap(VkDevice device, GpuReflectorCubeMap& cube);

// The buffers (and cube map, for SPEC_REFLECTOR_CUBE_MAP) one solve reads and writes.
struct SolverBindings {
  VkDescriptorSet set = VK_NULL_HANDLE;
  bool cubeMap = false;
};

// A descriptor pool for `maxBindings` calls of bindSolverBuffers; the caller
// destroys it (which frees the sets) with vkDestroyDescriptorPool.
VkDescriptorPool createSolverDescriptorPool(VkDevice device, uint32_t maxBindings);

// Allocates a set from `pool`. `vertices` holds vec4 positions, `results` one
// SolverResult (32 bytes) per vertex. Throws spec::Error when the pool is exhausted.
SolverBindings bindSolverBuffers(VkDevice device, const SolverPass& pass, VkDescriptorPool pool,
                                 VkBuffer vertices, VkBuffer results, const GpuReflectorCubeMap* cube = nullptr);

// Records the dispatches for vertices params.counts.y .. params.counts.x - 1
// (makeSolverParams: all of them; split when a dispatch
// would exceed the device's group-count limit). Throws spec::Error when the
// bindings do not match the reflector kind of `params`.
void recordSolve(VkCommandBuffer cmd, const SolverPass& pass, const SolverBindings& bindings,
                 const gpu_shared::SolverParams& params);

// Makes the solve's result writes visible to `dstStage` / `dstAccess`.
void solveResultsBarrier(VkCommandBuffer cmd, VkBuffer results, VkPipelineStageFlags2 dstStage,
                         VkAccessFlags2 dstAccess);

}  // namespace spec::reflection

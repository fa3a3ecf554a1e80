#pragma once
// The paper's reflection passes (section 3.3.6) as a frame hook recorded after
// the renderer's opaque pass, per reflector visible on screen:
//   0. solve: one SolverResult per world vertex (world_vertices.h), P and |PV|,
//      by the solver's compute pass (reflection/solver/solver_pass.h) recorded
//      into the same command buffer (SolverOptions::device Gpu, the default);
//      with device Cpu the CPU twin solves in prepareExactReflections and its
//      results are uploaded (the only work outside the command buffer);
//   1. compact (compute): every triangle of every other instance whose three
//      vertices converged is appended to a per-instance range of a compacted
//      index buffer, and its count to a VkDrawIndexedIndirectCommand; triangles
//      with a vertex that has no valid reflection are simply not there;
//   2. back faces: the frontmost back-facing polygons of the reflector into a
//      depth texture (a D32 image of its own, sampled later);
//   3. mask: the stencil of a depth-stencil image of the module (the frame's
//      depth is left intact for later hooks) set to 1 where the frame's
//      instance-id target shows this reflector: the opaque pass already did the
//      hidden-surface removal between reflector and scene, and its ids match its
//      pixels exactly (a redraw with an EQUAL depth test would need invariant
//      positions in both shaders);
//   4. reflected scene: depth cleared, stencil kept; each vertex is projected at
//      its P, the depth written is |PV| / depthRange (depthRange = the diagonal
//      of the scene's bounds: no |PV| between two points of the scene exceeds
//      it), so the depth test resolves occlusion inside the reflection;
//      stencil EQUAL 1; fragments whose interpolated P lies behind the back-face
//      depth (with SPEC_BACKFACE_DEPTH_SLACK) are discarded (self-occlusion of
//      the reflector; only meaningful for closed meshes, so an open reflector's
//      texture is just cleared to the far plane). Direction-dependent lighting
//      (paper 3.3.5): V is shaded with its BRDF, the lights as incoming and
//      V -> P as outgoing direction, with the renderer's shadow maps, into a
//      reflected-radiance image (cleared to 0, the reference's background);
//   5. composite: the reflector redrawn over the same stencil with its own
//      depth test and additive blending of
//      mirrorReflectance(base, metallic, dot(n, v)) * reflected radiance on top
//      of its direct shading from the forward pass (the formula in shading.h;
//      n: the mesh's interpolated normal turned towards the viewer).
// Several reflectors: each has its own solve, results, compacted triangles,
// back-face depth and stencil mask (rebuilt per reflector in the shared
// depth-stencil image: solve and compaction run for all of them first, then
// back faces, then mask + reflected scene + composite reflector by reflector).
// A reflector whose bounds fail boundsOnScreen (a CPU test of the eight corners
// of its world bounds against the clip planes) is skipped entirely: no solve,
// no pass, nothing recorded. The reflector's own instance is not reflected in itself (a concave
// reflector's self-reflection is missing, as in the paper's 4.4).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/gpu/timestamps.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene.h"
#include "reflection/envmap/reflector_setup.h"
#include "reflection/passes/world_vertices.h"
#include "reflection/solver/solver_options.h"
#include "reflection/solver/solver_pass.h"
#include "shared/solver_types.h"

namespace spec::reflection {

struct ExactReflector {
  ReflectorSetup setup;
  bool closed = false;        // the reflector mesh is closed: back-face test on
  gpu::Buffer results;        // SolverResult per world vertex (Upload for the CPU twin)
  gpu::Buffer resultsReadback;  // GPU solve with keepResults: a copy for the host
  GpuReflectorCubeMap cube;   // the model's cube map on the GPU (cube-map reflectors)
  SolverBindings solverBindings;
  gpu_shared::SolverParams params{};  // of the last prepared frame
  gpu::Buffer commands;       // VkDrawIndexedIndirectCommand per reflected instance
  gpu::Buffer compacted;      // surviving triangles' indices, per-instance ranges
  gpu::Image backDepth;       // D32_SFLOAT, frame size
  VkDescriptorSet computeSet = VK_NULL_HANDLE;
  VkDescriptorSet drawSet = VK_NULL_HANDLE;
  bool onScreen = false;      // decided by prepareExactReflections
  std::vector<gpu_shared::SolverResult> lastResults;  // of the last frame (see collectExactResults)
};

struct ExactReflections {
  const render::Renderer* renderer = nullptr;  // scene, shadow maps, frame size
  SolverOptions solver;
  bool keepResults = true;
  WorldVertexLayout layout;
  std::vector<glm::vec4> worldPositions;  // layout order
  gpu::Buffer worldPositionBuffer;        // the same on the GPU (the solver's input)
  SolverPass solverPass;
  VkDescriptorPool solverPool = VK_NULL_HANDLE;
  std::vector<ExactReflector> reflectors;
  float depthRange = 1.0f;

  gpu::Buffer reflectedInstances;  // ReflectedInstance per non-empty instance (STORAGE)
  std::vector<uint32_t> reflectedSlots;  // scene instance of each slot
  std::vector<uint32_t> slotTriangles;   // triangles of each slot
  std::vector<uint32_t> slotCompactedFirst;  // first compacted index of each slot
  gpu::Image depthStencil;               // D32_SFLOAT_S8_UINT, frame size
  gpu::Image reflection;                 // RGBA32F reflected radiance, frame size
  VkSampler pointSampler = VK_NULL_HANDLE;

  VkDescriptorSetLayout computeSetLayout = VK_NULL_HANDLE;
  VkDescriptorSetLayout drawSetLayout = VK_NULL_HANDLE;
  VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> materialSets;
  VkPipelineLayout computeLayout = VK_NULL_HANDLE;
  VkPipelineLayout drawLayout = VK_NULL_HANDLE;
  VkPipeline compactPipeline = VK_NULL_HANDLE;
  std::array<VkPipeline, 2> backFacePipelines{};  // [mirrored transform]
  VkPipeline maskPipeline = VK_NULL_HANDLE;
  VkPipeline reflectedPipeline = VK_NULL_HANDLE;
  VkPipeline compositePipeline = VK_NULL_HANDLE;

  glm::mat4 viewProjection{1.0f};
  glm::vec3 eye{0.0f};
  double cpuSolveMilliseconds = 0.0;  // of the last prepare
  gpu::TimestampQueries timestamps;   // per pass; null pool: no timestamps
};

// `renderer` (and its GpuScene) and `scene` (the one uploaded) must outlive the
// result. Throws spec::Error for bad solver options or an out-of-range reflector.
ExactReflections createExactReflections(const gpu::Context& ctx, VkCommandPool pool,
                                        const render::Renderer& renderer,
                                        const scene::Scene& scene,
                                        std::vector<ReflectorSetup> reflectors,
                                        const SolverOptions& solver = {},
                                        bool keepResults = true);
void destroyExactReflections(VkDevice device, ExactReflections& reflections);

// CPU part of a frame, before recording: the on-screen test per reflector and,
// for those on screen, the solver parameters (and, with the CPU twin, the solve
// and its upload). The previous frame using these buffers must have finished.
void prepareExactReflections(ExactReflections& reflections, const scene::Camera& camera);

// The hook body (passes 1-5 above for every on-screen reflector). Returns the
// frame targets in the uses frame_targets.h names.
void recordExactReflections(VkCommandBuffer cmd, ExactReflections& reflections,
                            const render::FrameTargets& targets);

// After the frame's fence: each on-screen reflector's results into lastResults
// (from the readback copy of a GPU solve when keepResults; the CPU twin's are
// there already). Off-screen reflectors get an empty vector.
void collectExactResults(VkDevice device, ExactReflections& reflections);

// GPU times of the last recorded frame, per pass summed over reflectors.
std::vector<gpu::PassTime> readExactPassTimes(VkDevice device,
                                              const ExactReflections& reflections);

}  // namespace spec::reflection

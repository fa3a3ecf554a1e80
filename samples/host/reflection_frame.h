#pragma once
// A host-side convenience over engine/render and the public reflection API:
// render a scene by one reflection method and get the picture, where the
// reflectors are, what each pass cost, and (exact method) the solver's
// per-vertex answers. The tool, the tests and the benchmarks use it.
//
//   ReflectionRenderer r = createReflectionRenderer(ctx, pool, scene, options);
//   ReflectionFrame frame = renderReflectionFrame(ctx, pool, r, camera);  // many times
//   destroyReflectionRenderer(ctx.device, r);
//
// Each frame is one command buffer: shadow, forward, then the method's hook
// (the exact method through include/specular/reflections.h as render_host.h
// records it, or envmap_reflections.h), then readback.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/buffer.h"
#include "engine/gpu/timestamps.h"
#include "engine/image/image.h"
#include "engine/render/gpu_scene.h"
#include "specular/reflections.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene.h"
#include "samples/host/envmap_reflections.h"
#include "samples/host/reflector_setup.h"
#include "samples/host/render_host.h"
#include "reflection/solver/solver_options.h"
#include "shared/solver_types.h"

namespace spec::gpu {
struct Context;
}

namespace spec::reflection {

enum class ReflectionMethod { Exact, EnvMap, None };

// "exact", "envmap", "none"; parseReflectionMethod throws
// spec::Error("--method: ...") for any other name.
const char* reflectionMethodName(ReflectionMethod method);
ReflectionMethod parseReflectionMethod(const std::string& name);

struct ReflectionRenderOptions {
  uint32_t width = 512;
  uint32_t height = 512;
  ReflectionMethod method = ReflectionMethod::Exact;
  SolverOptions solver;             // Exact (device Gpu only: the module solves on the GPU)
  SpecularEdges edges = SPECULAR_EDGES_CLIP_AND_REFINE;  // Exact: between the vertices
  EnvMapOptions envMap;             // EnvMap
  render::RendererOptions renderer;  // the main view's shadows
  // With directional lights, a finer shadow layer over the reflectors'
  // surroundings (lighting::ShadowFocus), the reflectors' bounds grown by this
  // times their largest side on every side, for the main view and the
  // environment map's capture alike; 0: none (one layer over the scene).
  // Unless the renderer options already name a focus.
  float shadowFocusMargin = 0.5f;
  std::vector<ReflectorSetup> reflectors;  // empty: defaultReflectorSetups(scene, meshCubeFaceSize)
  uint32_t meshCubeFaceSize = 256;
  // Exact: copy the solver's results back every frame (ReflectionFrame::solves);
  // off for timing, where the copy would be counted.
  bool keepSolverResults = true;
  // Exact: SPECULAR_SKIP_* rules turned off (to time them or test without them).
  uint32_t disabledSkipRules = 0;
  // Exact: the module's temporal reuse across frames (render_host.h).
  bool warmStart = false;
  bool reuseStaticSolutions = false;
  // Exact: every visible reflection on a non-convex mesh reflector, a second
  // on a concave analytic one (render_host.h).
  bool severalReflections = false;
};

struct ReflectorSolve {
  uint32_t instance = 0;  // the reflector
  bool onScreen = false;
  std::vector<gpu_shared::SolverResult> results;  // per world vertex (empty off screen)
  SpecularEdgeStats edges{};  // what the edge pass did (zero off screen or with the paper's edges)
};

struct ReflectionFrame {
  image::ImageRGBA image;             // linear radiance, row 0 at the top
  image::Mask reflectorMask;          // 1 where a reflector is the visible surface
  std::vector<uint32_t> instanceIds;  // instance index + 1 per pixel, 0: background
  std::vector<gpu::PassTime> passTimes;  // renderer's passes, then the method's own
  double cpuMilliseconds = 0.0;       // CPU work before recording (the method's preparation)
  double wallMilliseconds = 0.0;      // prepare + record + submit + wait + readback
  std::vector<ReflectorSolve> solves;  // Exact only
};

// The GPU scene and renderer live on the heap: the renderer and the passes keep
// pointers to them, which must survive moving a ReflectionRenderer.
struct ReflectionRenderer {
  const scene::Scene* scene = nullptr;
  ReflectionMethod method = ReflectionMethod::None;
  std::unique_ptr<render::GpuScene> gpuScene;
  std::unique_ptr<render::Renderer> renderer;
  host::RenderHost exact;    // when method is Exact: the module's context and objects
  std::vector<gpu::Buffer> solverResults;  // Exact, keepSolverResults: per reflector, readback
  uint32_t worldVertices = 0;              // Exact: the results' length
  VkQueryPool timestamps = VK_NULL_HANDLE;  // Exact: the module's timestamps (when the queue has them)
  EnvMapReflections envMap;  // when method is EnvMap
  float shadowFocusMargin = 0.0f;  // ReflectionRenderOptions's, for a new pose's focus
};

// ReflectionRenderOptions::shadowFocusMargin's focus for `scene`'s pose: none
// for a margin of 0 or a scene without reflectors.
std::optional<lighting::ShadowFocus> shadowFocus(const scene::Scene& scene, float margin);

// Uploads `scene` (which must outlive the result) and builds the method's
// passes. Throws spec::Error for bad sizes, options or scene data, and
// ("--cpu: ...") for SolverDevice::Cpu with the exact method.
ReflectionRenderer createReflectionRenderer(const gpu::Context& ctx, VkCommandPool pool,
                                            const scene::Scene& scene,
                                            const ReflectionRenderOptions& options);
void destroyReflectionRenderer(VkDevice device, ReflectionRenderer& renderer);

ReflectionFrame renderReflectionFrame(const gpu::Context& ctx, VkCommandPool pool,
                                      ReflectionRenderer& renderer, const scene::Camera& camera);

// One-shot: create, render one frame, destroy.
ReflectionFrame renderWithReflections(const gpu::Context& ctx, VkCommandPool pool,
                                      const scene::Scene& scene, const scene::Camera& camera,
                                      const ReflectionRenderOptions& options);

// The reflector pixels of an instance-id image (any reflector of `scene`).
image::Mask reflectorMask(const scene::Scene& scene, const std::vector<uint32_t>& instanceIds,
                          uint32_t width, uint32_t height);

}  // namespace spec::reflection

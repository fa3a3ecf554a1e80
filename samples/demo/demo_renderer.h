#pragma once
// Renders frames of the demo scene (demo_scene.h) by any method: the
// rasterizer with exact, environment-mapped or no reflections (one renderer
// kept across frames and moved with scene_animation.h, as a game does), or the
// Embree reference. Frame K depends only on K and the options, never on the
// frames rendered before it, except through the module's temporal reuse
// (warm start, static reuse), whose answers agree within the solver's tolerance.
//
//   DemoRenderer demo(&ctx, pool, options);   // ctx may be null for Embree
//   DemoFrame frame = demo.render(k);
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "engine/gpu/timestamps.h"
#include "engine/image/image.h"
#include "samples/demo/demo_scene.h"
#include "samples/host/reflection_frame.h"
#include "specular/reflections.h"

namespace spec::gpu {
struct Context;
}

namespace spec::demo {

enum class DemoMethod { Exact, EnvMap, None, Embree };

// "exact", "envmap", "none", "embree"; parseDemoMethod throws
// spec::Error("--method: ...") for any other name.
const char* demoMethodName(DemoMethod method);
DemoMethod parseDemoMethod(const std::string& name);

struct DemoOptions {
  uint32_t width = 640;
  uint32_t height = 360;
  DemoMethod method = DemoMethod::Exact;
  reflection::SolverOptions solver;
  // Exact: the module's temporal reuse (SpecularContextDesc, version 0.3).
  bool warmStart = true;
  bool reuseStaticSolutions = true;
  // Exact: copy the solver's results back every frame (DemoFrame::solves).
  bool keepSolverResults = false;
  uint32_t shadowResolution = 512;  // texels per side of each shadow-map layer
  uint32_t envMapFaceSize = 128;
  int embreeThreads = 0;  // 0: all cores
};

struct DemoFrame {
  uint32_t frame = 0;
  image::ImageRGBA image;             // linear radiance, row 0 at the top
  std::vector<uint32_t> instanceIds;  // instance index + 1, 0: background
  std::vector<reflection::ReflectorSolve> solves;  // Exact with keepSolverResults
  std::vector<gpu::PassTime> passTimes;            // raster methods: GPU time per pass
  double wallMilliseconds = 0.0;  // posing, rendering and reading back the frame
  SpecularFrameStats stats{SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof(SpecularFrameStats)};  // Exact
};

class DemoRenderer {
 public:
  // `ctx` and `pool` are needed by every method but Embree.
  DemoRenderer(const gpu::Context* ctx, VkCommandPool pool, const DemoOptions& options);
  ~DemoRenderer();
  DemoRenderer(const DemoRenderer&) = delete;
  DemoRenderer& operator=(const DemoRenderer&) = delete;

  DemoFrame render(uint32_t frame) { return render(frame, frame); }
  // Frame `frame` seen by the camera of frame `cameraFrame` (a camera move
  // over a frozen scene), or by `camera`.
  DemoFrame render(uint32_t frame, uint32_t cameraFrame) { return render(frame, demoCamera(cameraFrame)); }
  DemoFrame render(uint32_t frame, const scene::Camera& camera);
  // The scene as last posed, and its camera.
  const DemoScene& demo() const { return demo_; }
  const DemoOptions& options() const { return options_; }

 private:
  const gpu::Context* ctx_ = nullptr;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  DemoOptions options_;
  DemoScene demo_;
  std::optional<reflection::ReflectionRenderer> raster_;
};

// The raster methods' options for the demo scene (its reflector setups, the
// shadow and cube-map sizes of `options`); method left at its default.
reflection::ReflectionRenderOptions demoRenderOptions(const DemoOptions& options, const DemoScene& demo);

// The n-th percentile (0..100) of `values` by nearest rank; 0 for none.
double percentile(std::vector<double> values, double n);

}  // namespace spec::demo

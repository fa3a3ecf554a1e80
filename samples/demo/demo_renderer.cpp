#include "samples/demo/demo_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/base/error.h"
#include "engine/gpu/context.h"
#include "reflection/reference/reference_renderer.h"
#include "samples/demo/scene_animation.h"

namespace spec::demo {

const char* demoMethodName(DemoMethod method) {
  switch (method) {
    case DemoMethod::Exact: return "exact";
    case DemoMethod::EnvMap: return "envmap";
    case DemoMethod::None: return "none";
    case DemoMethod::Embree: return "embree";
  }
  return "unknown";
}

DemoMethod parseDemoMethod(const std::string& name) {
  for (DemoMethod method : {DemoMethod::Exact, DemoMethod::EnvMap, DemoMethod::None, DemoMethod::Embree})
    if (name == demoMethodName(method)) return method;
  fail("--method", "'" + name + "' is not one of exact, envmap, none, embree");
}

double percentile(std::vector<double> values, double n) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(n / 100.0 * double(values.size()));
  const size_t index = size_t(std::clamp(rank, 1.0, double(values.size()))) - 1;
  return values[index];
}

reflection::ReflectionRenderOptions demoRenderOptions(const DemoOptions& demoOptions, const DemoScene& demo) {
  reflection::ReflectionRenderOptions options;
  options.width = demoOptions.width;
  options.height = demoOptions.height;
  options.solver = demoOptions.solver;
  options.renderer.shadows.resolution = demoOptions.shadowResolution;
  options.envMap.faceSize = demoOptions.envMapFaceSize;
  options.envMap.renderer.shadows.resolution = demoOptions.shadowResolution;
  options.reflectors = demoReflectorSetups(demo);
  options.keepSolverResults = demoOptions.keepSolverResults;
  options.warmStart = demoOptions.warmStart;
  options.reuseStaticSolutions = demoOptions.reuseStaticSolutions;
  return options;
}

DemoRenderer::DemoRenderer(const gpu::Context* ctx, VkCommandPool pool, const DemoOptions& options)
    : ctx_(ctx), pool_(pool), options_(options), demo_(makeDemoScene()) {
  if (options_.width == 0 || options_.height == 0) fail("--size", "the image is empty");
  if (options_.method == DemoMethod::Embree) return;
  if (!ctx_ || !pool_) fail("demo renderer", "the raster methods need a Vulkan context");
  reflection::ReflectionRenderOptions render = demoRenderOptions(options_, demo_);
  render.method = options_.method == DemoMethod::Exact    ? reflection::ReflectionMethod::Exact
                  : options_.method == DemoMethod::EnvMap ? reflection::ReflectionMethod::EnvMap
                                                          : reflection::ReflectionMethod::None;
  raster_ = reflection::createReflectionRenderer(*ctx_, pool_, demo_.scene, render);
}

DemoRenderer::~DemoRenderer() {
  if (raster_) reflection::destroyReflectionRenderer(ctx_->device, *raster_);
}

DemoFrame DemoRenderer::render(uint32_t frame, const scene::Camera& viewer) {
  const auto start = std::chrono::steady_clock::now();
  poseDemoScene(demo_, frame);
  demo_.scene.cameras.at(0) = viewer;
  const scene::Camera& camera = demo_.scene.cameras.at(0);
  DemoFrame out;
  out.frame = frame;
  if (!raster_) {
    reference::ReferenceOptions options;
    options.width = options_.width;
    options.height = options_.height;
    options.threads = options_.embreeThreads;
    options.progress = false;
    options.instanceIds = true;
    reference::ReferenceResult result = reference::renderReference(demo_.scene, camera, options);
    out.image = std::move(result.image);
    out.instanceIds = std::move(result.instanceIds);
  } else {
    applyScenePose(*ctx_, pool_, *raster_);
    reflection::ReflectionFrame rendered = reflection::renderReflectionFrame(*ctx_, pool_, *raster_, camera);
    out.image = std::move(rendered.image);
    out.instanceIds = std::move(rendered.instanceIds);
    out.solves = std::move(rendered.solves);
    out.passTimes = std::move(rendered.passTimes);
    if (raster_->exact.context) out.stats = raster_->exact.lastStats;
  }
  out.wallMilliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace spec::demo

#include "reflection/passes/reflection_frame.h"

#include <chrono>
#include <exception>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"
#include "engine/render/frame_readback.h"

namespace spec::reflection {

const char* reflectionMethodName(ReflectionMethod method) {
  switch (method) {
    case ReflectionMethod::Exact: return "exact";
    case ReflectionMethod::EnvMap: return "envmap";
    case ReflectionMethod::None: return "none";
  }
  return "unknown";
}

ReflectionMethod parseReflectionMethod(const std::string& name) {
  for (ReflectionMethod method :
       {ReflectionMethod::Exact, ReflectionMethod::EnvMap, ReflectionMethod::None})
    if (name == reflectionMethodName(method)) return method;
  fail("--method", "'" + name + "' is not one of exact, envmap, none");
}

image::Mask reflectorMask(const scene::Scene& scene, const std::vector<uint32_t>& instanceIds,
                          uint32_t width, uint32_t height) {
  if (instanceIds.size() != size_t(width) * height)
    fail("instance ids", std::to_string(instanceIds.size()) + " values for a " +
                             std::to_string(width) + "x" + std::to_string(height) + " image");
  image::Mask mask{width, height, std::vector<uint8_t>(instanceIds.size(), 0)};
  for (size_t i = 0; i < instanceIds.size(); ++i) {
    const uint32_t id = instanceIds[i];
    mask.values[i] = id > 0 && id <= scene.instances.size() &&
                     scene.instances[id - 1].reflector.has_value();
  }
  return mask;
}

ReflectionRenderer createReflectionRenderer(const gpu::Context& ctx, VkCommandPool pool,
                                            const scene::Scene& scene,
                                            const ReflectionRenderOptions& options) {
  ReflectionRenderer r;
  r.scene = &scene;
  r.method = options.method;
  gpu::ScopeExit cleanup([&] {
    if (std::uncaught_exceptions() > 0) destroyReflectionRenderer(ctx.device, r);
  });
  r.gpuScene = std::make_unique<render::GpuScene>(render::uploadScene(ctx, pool, scene));
  r.renderer = std::make_unique<render::Renderer>(render::createRenderer(
      ctx, pool, *r.gpuScene, options.width, options.height, options.renderer));
  if (options.method == ReflectionMethod::None) return r;
  std::vector<ReflectorSetup> setups =
      options.reflectors.empty() ? defaultReflectorSetups(scene, options.meshCubeFaceSize)
                                 : options.reflectors;
  if (options.method == ReflectionMethod::Exact)
    r.exact = createExactReflections(ctx, pool, *r.renderer, scene, std::move(setups), options.solver,
                                     options.keepSolverResults);
  else
    r.envMap = createEnvMapReflections(ctx, pool, *r.gpuScene, r.renderer->targets,
                                       std::move(setups), options.envMap);
  return r;
}

void destroyReflectionRenderer(VkDevice device, ReflectionRenderer& r) {
  if (r.exact.renderer) destroyExactReflections(device, r.exact);
  if (r.envMap.scene) destroyEnvMapReflections(device, r.envMap);
  if (r.renderer) render::destroyRenderer(device, *r.renderer);
  if (r.gpuScene) render::destroyGpuScene(device, *r.gpuScene);
  r = ReflectionRenderer{};
}

ReflectionFrame renderReflectionFrame(const gpu::Context& ctx, VkCommandPool pool,
                                      ReflectionRenderer& r, const scene::Camera& camera) {
  const auto start = std::chrono::steady_clock::now();
  const VkExtent2D extent = r.renderer->targets.extent;
  std::vector<render::FrameHook> hooks;
  if (r.method == ReflectionMethod::Exact) {
    prepareExactReflections(r.exact, camera);
    hooks.push_back([&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
      recordExactReflections(cmd, r.exact, targets);
    });
  } else if (r.method == ReflectionMethod::EnvMap) {
    prepareEnvMapReflections(r.envMap, camera, extent);
    hooks.push_back([&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
      recordEnvMapReflections(cmd, r.envMap, targets);
    });
  }
  const auto prepared = std::chrono::steady_clock::now();
  render::RenderedFrame rendered = render::renderToImage(ctx, pool, *r.renderer, camera, hooks);
  const auto done = std::chrono::steady_clock::now();

  ReflectionFrame frame;
  frame.image = std::move(rendered.image);
  frame.instanceIds = std::move(rendered.instanceIds);
  frame.reflectorMask = reflectorMask(*r.scene, frame.instanceIds, extent.width, extent.height);
  frame.passTimes = std::move(rendered.passTimes);
  const std::vector<gpu::PassTime> own = r.method == ReflectionMethod::Exact
                                             ? readExactPassTimes(ctx.device, r.exact)
                                         : r.method == ReflectionMethod::EnvMap
                                             ? readEnvMapPassTimes(ctx.device, r.envMap)
                                             : std::vector<gpu::PassTime>{};
  frame.passTimes.insert(frame.passTimes.end(), own.begin(), own.end());
  frame.cpuMilliseconds = std::chrono::duration<double, std::milli>(prepared - start).count();
  frame.wallMilliseconds = std::chrono::duration<double, std::milli>(done - start).count();
  if (r.method == ReflectionMethod::Exact) {
    collectExactResults(ctx.device, r.exact);
    for (ExactReflector& x : r.exact.reflectors)
      frame.solves.push_back({x.setup.surface.instance, x.onScreen, x.lastResults});
  }
  return frame;
}

ReflectionFrame renderWithReflections(const gpu::Context& ctx, VkCommandPool pool,
                                      const scene::Scene& scene, const scene::Camera& camera,
                                      const ReflectionRenderOptions& options) {
  ReflectionRenderer r = createReflectionRenderer(ctx, pool, scene, options);
  gpu::ScopeExit cleanup([&] { destroyReflectionRenderer(ctx.device, r); });
  return renderReflectionFrame(ctx, pool, r, camera);
}

}  // namespace spec::reflection

#include "samples/host/reflection_frame.h"

#include <chrono>
#include <cstring>
#include <exception>
#include <optional>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/check.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"
#include "engine/render/frame_readback.h"
#include "engine/scene/scene_stats.h"
#include "samples/host/world_vertices.h"
#include "specular/reflections.h"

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

namespace {

// Where a reflector's readback holds its edge statistics: after its results.
VkDeviceSize edgeStatsOffset(const ReflectionRenderer& r) {
  return std::max<VkDeviceSize>(1, r.worldVertices) * sizeof(gpu_shared::SolverResult);
}

// The exact method through the public API, as render_host.h hosts it: the
// module's context on this device, the solver settings, the reflectors.
void createExact(const gpu::Context& ctx, VkCommandPool pool, ReflectionRenderer& r,
                 std::vector<ReflectorSetup> setups, const ReflectionRenderOptions& options) {
  validateSolverOptions(options.solver);
  if (options.solver.device == SolverDevice::Cpu)
    fail("--cpu", "the exact method renders with the module's GPU solver only "
                  "(`specular solve --cpu` runs the CPU twin)");
  host::RenderHostOptions hostOptions;
  hostOptions.solver = options.solver.kind == SolverKind::Rh06 ? SPECULAR_SOLVER_RH06
                                                               : SPECULAR_SOLVER_ROBUST;
  hostOptions.maxIterations = options.solver.maxIterations;
  hostOptions.tolerancePixels = options.solver.tolerancePx;
  hostOptions.edges = options.edges;
  hostOptions.meshCubeFaceSize = options.meshCubeFaceSize;
  hostOptions.disabledSkipRules = options.disabledSkipRules;
  hostOptions.warmStart = options.warmStart;
  hostOptions.reuseStaticSolutions = options.reuseStaticSolutions;
  hostOptions.severalReflections = options.severalReflections;
  hostOptions.reflectors = std::move(setups);
  r.exact = host::createRenderHost(ctx, pool, *r.renderer, *r.scene, hostOptions);
  r.worldVertices = worldVertexLayout(*r.scene).count;
  if (options.keepSolverResults)
    for (size_t i = 0; i < r.exact.reflectors.size(); ++i)
      r.solverResults.push_back(gpu::createBuffer(
          ctx, edgeStatsOffset(r) + sizeof(SpecularEdgeStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
          gpu::MemoryDomain::Readback));
  if (ctx.timestampValidBits != 0) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = SPECULAR_TIMESTAMP_COUNT;
    VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &r.timestamps));
  }
}

// The module's four timestamps (start, solve done, compaction done, end) as
// the passes they bound.
std::vector<gpu::PassTime> exactPassTimes(const gpu::Context& ctx, const ReflectionRenderer& r) {
  if (!r.timestamps) return {};
  uint64_t ticks[SPECULAR_TIMESTAMP_COUNT];
  VK_CHECK(vkGetQueryPoolResults(ctx.device, r.timestamps, 0, SPECULAR_TIMESTAMP_COUNT,
                                 sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  const uint64_t mask =
      ctx.timestampValidBits >= 64 ? ~0ull : (1ull << ctx.timestampValidBits) - 1;
  const double period = ctx.properties.limits.timestampPeriod;
  const char* names[] = {"solve", "compact", "reflection passes"};
  std::vector<gpu::PassTime> times;
  for (uint32_t i = 0; i + 1 < SPECULAR_TIMESTAMP_COUNT; ++i)
    times.push_back({names[i], gpu::elapsedMilliseconds(ticks[i], ticks[i + 1], mask, period)});
  return times;
}

// The hook body: the frame, then each reflector's results into its readback.
void recordExact(VkCommandBuffer cmd, ReflectionRenderer& r, const scene::Camera& camera,
                 const render::FrameTargets& targets, std::vector<VkDeviceSize>& written) {
  if (r.timestamps) vkCmdResetQueryPool(cmd, r.timestamps, 0, SPECULAR_TIMESTAMP_COUNT);
  host::recordRenderHost(cmd, r.exact, *r.renderer, camera, targets, 0, r.timestamps, 0);
  written.assign(r.solverResults.size(), 0);
  for (uint32_t i = 0; i < r.solverResults.size(); ++i) {
    const SpecularResult result = specularCmdCopySolverResults(
        r.exact.context, cmd, 0, i, r.solverResults[i].buffer, 0, &written[i]);
    if (result != SPECULAR_SUCCESS)
      fail("specularCmdCopySolverResults", specularResultName(result));
    // Zero unless the module writes them (an off-screen reflector, the paper's edges).
    vkCmdFillBuffer(cmd, r.solverResults[i].buffer, edgeStatsOffset(r), sizeof(SpecularEdgeStats), 0);
    gpu::bufferBarrier(cmd, r.solverResults[i].buffer, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const SpecularResult stats = specularCmdCopyEdgeStats(
        r.exact.context, cmd, 0, i, r.solverResults[i].buffer, edgeStatsOffset(r), nullptr);
    if (stats != SPECULAR_SUCCESS) fail("specularCmdCopyEdgeStats", specularResultName(stats));
    gpu::bufferBarrier(cmd, r.solverResults[i].buffer, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                       VK_ACCESS_2_HOST_READ_BIT);
  }
}

}  // namespace

std::optional<lighting::ShadowFocus> shadowFocus(const scene::Scene& scene, float margin) {
  lighting::ShadowFocus focus;
  if (!(margin > 0.0f) || !scene::reflectorSurroundings(scene, margin, focus.lo, focus.hi)) return std::nullopt;
  return focus;
}

ReflectionRenderer createReflectionRenderer(const gpu::Context& ctx, VkCommandPool pool,
                                            const scene::Scene& scene,
                                            const ReflectionRenderOptions& options) {
  ReflectionRenderer r;
  r.scene = &scene;
  r.method = options.method;
  r.shadowFocusMargin = options.shadowFocusMargin;
  gpu::ScopeExit cleanup([&] {
    if (std::uncaught_exceptions() > 0) destroyReflectionRenderer(ctx.device, r);
  });
  r.gpuScene = std::make_unique<render::GpuScene>(render::uploadScene(ctx, pool, scene));
  const std::optional<lighting::ShadowFocus> focus = shadowFocus(scene, options.shadowFocusMargin);
  render::RendererOptions rendererOptions = options.renderer;
  if (!rendererOptions.shadows.focus) rendererOptions.shadows.focus = focus;
  r.renderer = std::make_unique<render::Renderer>(
      render::createRenderer(ctx, pool, *r.gpuScene, options.width, options.height, rendererOptions));
  if (options.method == ReflectionMethod::Exact) {
    createExact(ctx, pool, r, options.reflectors, options);
  } else if (options.method == ReflectionMethod::EnvMap) {
    std::vector<ReflectorSetup> setups =
        options.reflectors.empty() ? defaultReflectorSetups(scene, options.meshCubeFaceSize)
                                   : options.reflectors;
    EnvMapOptions envMap = options.envMap;
    if (!envMap.renderer.shadows.focus) envMap.renderer.shadows.focus = focus;
    r.envMap = createEnvMapReflections(ctx, pool, *r.gpuScene, r.renderer->targets, std::move(setups), envMap);
  }
  return r;
}

void destroyReflectionRenderer(VkDevice device, ReflectionRenderer& r) {
  if (r.exact.context) host::destroyRenderHost(r.exact);
  for (gpu::Buffer& buffer : r.solverResults) gpu::destroyBuffer(device, buffer);
  if (r.timestamps) vkDestroyQueryPool(device, r.timestamps, nullptr);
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
  std::vector<VkDeviceSize> written;
  if (r.method == ReflectionMethod::Exact) {
    hooks.push_back([&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
      recordExact(cmd, r, camera, targets, written);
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
  // Nothing on screen: the module recorded no pass worth naming.
  const std::vector<gpu::PassTime> own =
      r.method == ReflectionMethod::Exact
          ? (r.exact.lastStats.reflectorsOnScreen > 0 ? exactPassTimes(ctx, r)
                                                      : std::vector<gpu::PassTime>{})
      : r.method == ReflectionMethod::EnvMap ? readEnvMapPassTimes(ctx.device, r.envMap)
                                             : std::vector<gpu::PassTime>{};
  frame.passTimes.insert(frame.passTimes.end(), own.begin(), own.end());
  frame.cpuMilliseconds = std::chrono::duration<double, std::milli>(prepared - start).count();
  frame.wallMilliseconds = std::chrono::duration<double, std::milli>(done - start).count();
  if (r.method == ReflectionMethod::Exact) {
    for (uint32_t i = 0; i < r.exact.reflectors.size(); ++i) {
      ReflectorSolve& solve = frame.solves.emplace_back();
      solve.instance = r.exact.reflectors[i].instance;
      solve.onScreen = (r.exact.lastStats.reflectorsOnScreen > 0) &&
                       (i < written.size() ? written[i] > 0 : true);
      if (i >= written.size() || written[i] == 0) continue;
      gpu::invalidateBuffer(ctx.device, r.solverResults[i]);
      const auto* data = static_cast<const gpu_shared::SolverResult*>(r.solverResults[i].mapped);
      solve.results.assign(data, data + written[i] / sizeof(gpu_shared::SolverResult));
      std::memcpy(&solve.edges, static_cast<const char*>(r.solverResults[i].mapped) + edgeStatsOffset(r),
                    sizeof(solve.edges));
    }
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

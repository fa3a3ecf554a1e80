#include "reflection/solver/scene_solve.h"

#include <optional>

#include "engine/base/error.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/gpu_solve.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/solver_pass.h"

namespace spec::reflection {
namespace {

// A GPU context, command pool and solver pass: the caller's, or owned here.
class GpuSession {
 public:
  GpuSession(const gpu::Context* context, VkCommandPool pool) {
    if (context) {
      context_ = context;
    } else {
      owned_ = gpu::createContext({});
      context_ = &*owned_;
    }
    try {
      if (!pool) ownedPool_ = gpu::createCommandPool(context_->device, context_->queueFamily);
      pool_ = pool ? pool : ownedPool_;
      pass_ = createSolverPass(*context_);
    } catch (...) {
      release();
      throw;
    }
  }
  ~GpuSession() {
    destroySolverPass(context_->device, pass_);
    release();
  }
  GpuSession(const GpuSession&) = delete;
  GpuSession& operator=(const GpuSession&) = delete;

  const gpu::Context& context() const { return *context_; }
  VkCommandPool pool() const { return pool_; }
  const SolverPass& pass() const { return pass_; }

 private:
  void release() {
    if (ownedPool_) vkDestroyCommandPool(context_->device, ownedPool_, nullptr);
    if (owned_) gpu::destroyContext(*owned_);
  }

  std::optional<gpu::Context> owned_;
  const gpu::Context* context_ = nullptr;
  VkCommandPool ownedPool_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  SolverPass pass_;
};

struct VertexSource {
  uint32_t instance;
  uint32_t vertex;
};

}  // namespace

ReflectorModel reflectorModel(const scene::Scene& scene, const ReflectorSurface& surface, uint32_t cubeMapFaceSize) {
  if (surface.shape != scene::ReflectorShape::Mesh) return analyticReflector(surface.ellipsoid, surface.center);
  return cubeMapReflector(std::make_shared<ReflectorCubeMap>(
      buildCubeMapFromMesh(scene, surface.instance, surface.center, cubeMapFaceSize)));
}

SceneSolve solveScene(const scene::Scene& scene, const scene::Camera& camera, uint32_t width, uint32_t height,
                      const SolverOptions& options, const gpu::Context* gpu, VkCommandPool pool,
                      uint32_t cubeMapFaceSize) {
  validateSolverOptions(options);
  const std::vector<ReflectorSurface> reflectors = findReflectors(scene);
  if (reflectors.empty()) fail("scene", "has no reflector (node extras \"reflector\")");
  const SolverView view = solverView(camera, width, height);

  std::optional<GpuSession> session;
  if (options.device == SolverDevice::Gpu) session.emplace(gpu, pool);

  SceneSolve solve;
  for (const ReflectorSurface& surface : reflectors) {
    const ReflectorModel model = reflectorModel(scene, surface, cubeMapFaceSize);
    std::vector<glm::vec4> positions;
    std::vector<VertexSource> sources;
    for (uint32_t i = 0; i < scene.instances.size(); ++i) {
      if (i == surface.instance) continue;
      const scene::Instance& instance = scene.instances[i];
      if (instance.mesh >= scene.meshes.size()) fail(instance.name, "mesh index out of range");
      const scene::Mesh& mesh = scene.meshes[instance.mesh];
      for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        positions.push_back(instance.transform * glm::vec4(mesh.vertices[v].position, 1.0f));
        sources.push_back({i, v});
      }
    }
    if (positions.empty()) continue;
    const gpu_shared::SolverParams params = makeSolverParams(model, view, options, uint32_t(positions.size()));
    std::vector<gpu_shared::SolverResult> results;
    if (session) {
      GpuReflectorCubeMap cube;
      if (model.cubeMap) cube = uploadReflectorCubeMap(session->context(), session->pool(), *model.cubeMap);
      const gpu::ScopeExit release([&] {
        if (model.cubeMap) destroyReflectorCubeMap(session->context().device, cube);
      });
      GpuSolve gpuSolve = solveOnGpu(session->context(), session->pool(), session->pass(), params, positions,
                                     model.cubeMap ? &cube : nullptr);
      results = std::move(gpuSolve.results);
      for (double ms : gpuSolve.gpuMilliseconds) solve.gpuMilliseconds += ms;
    } else {
      results = solveOnCpu(params, positions, model.cubeMap.get());
    }
    for (size_t k = 0; k < results.size(); ++k) {
      VertexReflection r;
      r.reflector = surface.instance;
      r.instance = sources[k].instance;
      r.mesh = scene.instances[sources[k].instance].mesh;
      r.vertex = sources[k].vertex;
      r.position = glm::vec3(positions[k]);
      r.point = glm::vec3(results[k].pointLength);
      r.pathLength = results[k].pointLength.w;
      r.iterations = results[k].iterations;
      r.status = SolverStatus(results[k].status);
      solve.vertices.push_back(r);
    }
  }
  return solve;
}

}  // namespace spec::reflection

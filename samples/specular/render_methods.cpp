#include "samples/specular/render_methods.h"

#include <cstdio>

#include "reflection/reference/reference_renderer.h"

namespace spec::cli {

RenderOutput renderRaster(GpuSession& gpu, const scene::Scene& scene, const scene::Camera& camera,
                          const reflection::ReflectionRenderOptions& options) {
  reflection::ReflectionFrame frame =
      reflection::renderWithReflections(gpu.context(), gpu.pool(), scene, camera, options);
  gpu.finish();
  double totalMs = 0.0;
  for (const gpu::PassTime& pass : frame.passTimes) {
    std::printf("gpu pass %-24s %9.3f ms\n", pass.name.c_str(), pass.milliseconds);
    totalMs += pass.milliseconds;
  }
  std::printf("gpu total %-23s %9.3f ms\n", "", totalMs);
  if (frame.cpuMilliseconds > 0.0) std::printf("cpu prepare %-21s %9.3f ms\n", "", frame.cpuMilliseconds);
  std::printf("frame wall time %-17s %9.3f ms\n", "", frame.wallMilliseconds);
  for (const reflection::ReflectorSolve& solve : frame.solves) {
    const SpecularEdgeStats& e = solve.edges;
    if (e.trianglesListed > 0)
      std::printf("edge pass (instance %u): %u triangles listed, %u refined, %u clipped, %u pieces drawn\n",
                  solve.instance, e.trianglesListed, e.trianglesRefined, e.trianglesClipped,
                  e.extraTriangles);
  }
  return {std::move(frame.image), std::move(frame.instanceIds), std::move(frame.solves)};
}

RenderOutput renderEmbree(const Arguments& args, const scene::Scene& scene, const scene::Camera& camera,
                          uint32_t width, uint32_t height) {
  reference::ReferenceOptions options;
  options.width = width;
  options.height = height;
  options.bounces = int(args.integer("--bounces", 0, 16).value_or(1));
  options.threads = int(args.integer("--threads", 0, 1024).value_or(0));
  options.instanceIds = true;
  reference::ReferenceResult result = reference::renderReference(scene, camera, options);
  std::printf("embree build %-20s %9.3f ms\n", "", result.buildMilliseconds);
  std::printf("embree frame %-20s %9.3f ms\n", "", result.renderMilliseconds);
  return {std::move(result.image), std::move(result.instanceIds), {}};
}

}  // namespace spec::cli

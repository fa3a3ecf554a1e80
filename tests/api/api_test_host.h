#pragma once
// The test side of the host API: a scene on engine/render (a host with its own
// GpuScene, renderer and shadow maps) with the module recorded into its frames
// through samples/host/render_host.h, and objects moved between frames the way
// a host engine moves them (its instance buffer and the module's instance
// list, no re-upload of geometry).
#include <memory>
#include <vector>

#include "engine/gpu/context.h"
#include "engine/image/compare.h"
#include "engine/image/image.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene.h"
#include "reflection/reference/reference_renderer.h"
#include "samples/host/render_host.h"
#include "shared/solver_types.h"

namespace spec::api_test {

struct TestHost {
  scene::Scene scene;  // kept in step with every move (for the reference)
  std::unique_ptr<render::GpuScene> gpuScene;
  std::unique_ptr<render::Renderer> renderer;
  host::RenderHost host;
};

// Shadows are redrawn every frame, since objects move.
TestHost createTestHost(const gpu::Context& ctx, VkCommandPool pool, const scene::Scene& scene,
                        uint32_t size, const host::RenderHostOptions& options = {});
void destroyTestHost(VkDevice device, TestHost& host);

// Moves scene instance `instance` to `objectToWorld` in the renderer's
// GpuScene, the module's instance list (and reflector list, when it is a
// reflector) and `host.scene`.
void moveInstance(const gpu::Context& ctx, VkCommandPool pool, TestHost& host, uint32_t instance,
                  const glm::mat4& objectToWorld);

struct Frame {
  image::ImageRGBA image;
  std::vector<uint32_t> instanceIds;
};

// One frame (shadow, forward, the module in slot `frameSlot`), read back.
Frame renderFrame(const gpu::Context& ctx, VkCommandPool pool, TestHost& host,
                  const scene::Camera& camera, uint32_t frameSlot = 0);

// The solver results of the host's first reflector (its largest patch when
// split) in one frame of `camera` in slot 0, by specularCmdCopySolverResults:
// `count` of them (the frame's world vertices); empty when the copy fails or
// writes another size.
std::vector<gpu_shared::SolverResult> solverResultsOf(const gpu::Context& ctx, VkCommandPool pool,
                                                      TestHost& host, const scene::Camera& camera,
                                                      size_t count);

// Pixels whose instance id (index + 1) is `instance`; size x size.
image::Mask idMask(const std::vector<uint32_t>& ids, uint32_t instance, uint32_t size);
// The pixels set in both.
image::Mask both(const image::Mask& a, const image::Mask& b);
// compareImages over `mask`.
image::CompareResult compareOn(const image::ImageRGBA& a, const image::ImageRGBA& b,
                               const image::Mask& mask);
// The Embree reference at size x size with instance ids, on 2 threads.
reference::ReferenceResult referenceOf(const scene::Scene& scene, const scene::Camera& camera,
                                       uint32_t size);
// A context description on the test's device (colour RGBA32F, ids as mask).
SpecularContextDesc testContextDesc(const gpu::Context& ctx, uint32_t framesInFlight = 1);

}  // namespace spec::api_test

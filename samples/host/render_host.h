#pragma once
// engine/render as one host of the public reflection API
// (include/specular/reflections.h), as any engine would use it: its GpuScene's
// vertex and index buffers registered as meshes by reference, its instances,
// lights and shadow maps handed in every frame, the method recorded into its
// frame as a hook after the opaque pass, the mask from its instance-id target.
//
//   RenderHost host = createRenderHost(ctx, pool, renderer, scene, options);
//   // per frame, inside a render::FrameHook:
//   recordRenderHost(cmd, host, renderer, camera, targets, slot);
//   destroyRenderHost(host);  // after the device finished every frame
//
// Objects move by editing host.instances[i].objectToWorld and
// host.reflectors[r].objectToWorld before recording a frame; nothing else is
// rebuilt. (engine/render's own GpuScene and shadow maps are static: a moving
// scene's direct shading and shadows are the renderer's business.)
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/render/renderer.h"
#include "engine/scene/scene.h"
#include "samples/host/reflector_setup.h"
#include "specular/reflections.h"

namespace spec::gpu {
struct Context;
}

namespace spec::host {

struct RenderHostOptions {
  uint32_t framesInFlight = 1;
  SpecularSolver solver = SPECULAR_SOLVER_ROBUST;
  uint32_t maxIterations = 0;  // 0: the module's default
  float tolerancePixels = 0.0f;
  SpecularEdges edges = SPECULAR_EDGES_CLIP_AND_REFINE;  // between the reflected vertices
  // The module's temporal reuse (SpecularContextDesc::warmStart, reuseStaticSolutions).
  bool warmStart = false;
  bool reuseStaticSolutions = false;
  // Every visible reflection of a vertex on a non-convex mesh reflector, and
  // a second one on a concave analytic one (SpecularContextDesc::severalReflections).
  bool severalReflections = false;
  uint32_t meshCubeFaceSize = 256;
  VkFormat colorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // engine/render's colour target
  // ID_IMAGE: the renderer's instance ids (exact); DEPTH: its depth buffer.
  SpecularMaskSource maskSource = SPECULAR_MASK_SOURCE_ID_IMAGE;
  // The reflectors and how each is solved (e.g. a concave bowl's inner sphere);
  // empty: every reflector the scene marks, an analytic one clipped to its
  // mesh's bounds. A setup's CPU cube map is not used, only its face size.
  std::vector<reflection::ReflectorSetup> reflectors;
  // The reflected scene's shadows: the renderer's shadow maps handed in every
  // frame, the module's own shadow pass (SpecularContextDesc::ownShadowMapSize
  // at the renderer's map size, over the scene's bounds), or none.
  enum class Shadows { HostMaps, ModulePass, None };
  Shadows shadows = Shadows::HostMaps;
  uint32_t disabledSkipRules = 0;  // SPECULAR_SKIP_* bits (SpecularContextDesc)
};

struct RenderHost {
  SpecularContext context = nullptr;
  std::vector<SpecularMesh> meshes;             // per scene mesh
  std::vector<SpecularReflectorShape> shapes;   // per reflector
  std::vector<SpecularInstance> instances;      // per scene instance
  std::vector<SpecularReflector> reflectors;    // per reflector (findReflectors order)
  std::vector<SpecularLight> lights;            // the scene's, as the renderer packed them
  std::vector<SpecularLightShadow> lightShadows;
  std::vector<float> layerMatrices;             // 16 per shadow layer
  SpecularMaskSource maskSource = SPECULAR_MASK_SOURCE_ID_IMAGE;
  SpecularFrameStats lastStats{SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof(SpecularFrameStats)};
  // Handed to every frame (SpecularFrameDesc::passRecorded), e.g. by a benchmark.
  PFN_specularPassRecorded passRecorded = nullptr;
  void* passRecordedUserData = nullptr;
  // The next recorded frame's SpecularFrameDesc::verticesChanged (the host
  // rewrote vertex data), and its structSize (0: this header's; a smaller one
  // is what a host built against an older header passes).
  bool verticesChanged = false;
  uint32_t frameStructSize = 0;
};

// A context description on `ctx`'s device (instance, devices, queue family,
// the loader's proc-address functions), the rest at its defaults.
SpecularContextDesc contextDescOnDevice(const gpu::Context& ctx, uint32_t framesInFlight, VkFormat colorFormat,
                                        SpecularMaskSource maskSource);

// Throws spec::Error naming the call and the module's result for anything the
// module refuses (its log line is in the message).
RenderHost createRenderHost(const gpu::Context& ctx, VkCommandPool pool,
                            const render::Renderer& renderer, const scene::Scene& scene,
                            const RenderHostOptions& options = {});
void destroyRenderHost(RenderHost& host);

// The hook body: the instance ids become a texture for the mask and return to
// the use frame_targets.h promises. `timestamps` (optional) receives
// SPECULAR_TIMESTAMP_COUNT queries at `firstTimestamp`.
void recordRenderHost(VkCommandBuffer cmd, RenderHost& host, const render::Renderer& renderer,
                      const scene::Camera& camera, const render::FrameTargets& targets,
                      uint32_t frameSlot, VkQueryPool timestamps = VK_NULL_HANDLE,
                      uint32_t firstTimestamp = 0);

// The frame description of recordRenderHost without its targets (colour and
// mask are the caller's), for hosts that composite into another image.
SpecularFrameDesc renderHostFrame(const RenderHost& host, const render::Renderer& renderer,
                                  const scene::Camera& camera, VkExtent2D extent,
                                  uint32_t frameSlot);

// The column-major float[16] of a matrix (the API's layout).
void storeMatrix(const glm::mat4& m, float out[16]);

}  // namespace spec::host

#pragma once
// The environment-map baseline as a frame hook: per reflector visible on
// screen, a cube map captured from its centre O (cube_capture.h), then the
// reflector redrawn over its visible pixels (those whose instance id is the
// reflector's: the opaque pass's own hidden-surface removal) with additive
// blending of
//   mirrorReflectance(base, metallic, dot(n, v)) * cube(lookup direction)
// on top of the reflector's own direct shading from the forward pass, the
// formula of shaders/shared/shading.h. n is the reflector mesh's interpolated
// normal turned towards the viewer. The lookup direction is reflect(-v, n)
// (infinitely distant environment), or with `parallaxCorrected` the
// box-projected one of reflection probes: the reflected ray from the shaded
// point meets the box (default: the scene's bounds) at x, and the cube is read
// towards x - O. A depth image of its own keeps only the reflector's frontmost
// surface, so overlapping front faces do not add twice.
// Cost: the capture runs every frame (the scene may move), six full renders of
// the scene (shadow maps included) at the face size per on-screen reflector;
// on lavapipe with 102k triangles (measured 2026-12-12) six 128^2 faces cost
// about 1.7x one 512^2 view, and 2.5-2.8x at 512^2 faces: geometry dominates.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/image.h"
#include "engine/gpu/timestamps.h"
#include "engine/render/frame_targets.h"
#include "engine/render/gpu_scene.h"
#include "engine/scene/scene.h"
#include "samples/host/cube_capture.h"
#include "samples/host/reflector_setup.h"

namespace spec::reflection {

struct EnvMapOptions {
  uint32_t faceSize = 256;
  bool parallaxCorrected = false;
  std::optional<glm::vec3> boxMin;  // parallax box; default: the scene's bounds
  std::optional<glm::vec3> boxMax;
  float znear = 0.01f;  // of the face cameras
  render::RendererOptions renderer;  // shadows of the face renderer
};

struct EnvMapReflector {
  ReflectorSetup setup;
  CubeCapture capture;
  VkDescriptorSet set = VK_NULL_HANDLE;
  bool onScreen = false;  // decided by prepareEnvMapReflections
};

struct EnvMapReflections {
  const render::GpuScene* scene = nullptr;
  EnvMapOptions options;
  std::vector<EnvMapReflector> reflectors;
  gpu::Image depth;  // D32_SFLOAT, the frame's size: the reflector's own depth test
  VkSampler cubeSampler = VK_NULL_HANDLE;
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> materialSets;
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkSampler idSampler = VK_NULL_HANDLE;  // nearest, for texelFetch of the instance ids
  glm::mat4 viewProjection{1.0f};
  glm::vec3 eye{0.0f};
  gpu::TimestampQueries timestamps;  // "envmap capture", "envmap shade"; null pool: none
};

// `targets` gives the frame size and the instance-id image the hook reads;
// `scene` must outlive the result. Throws spec::Error for bad options.
EnvMapReflections createEnvMapReflections(const gpu::Context& ctx, VkCommandPool pool,
                                          const render::GpuScene& scene,
                                          const render::FrameTargets& targets,
                                          std::vector<ReflectorSetup> reflectors,
                                          const EnvMapOptions& options = {});
void destroyEnvMapReflections(VkDevice device, EnvMapReflections& reflections);

// CPU part of a frame: the camera and which reflectors are on screen.
void prepareEnvMapReflections(EnvMapReflections& reflections, const scene::Camera& camera,
                              VkExtent2D extent);

// The hook body: capture and shade every on-screen reflector. Returns the
// frame targets in the uses frame_targets.h names.
void recordEnvMapReflections(VkCommandBuffer cmd, EnvMapReflections& reflections,
                             const render::FrameTargets& targets);

// GPU times of the last recorded frame (after its fence).
std::vector<gpu::PassTime> readEnvMapPassTimes(VkDevice device,
                                               const EnvMapReflections& reflections);

}  // namespace spec::reflection

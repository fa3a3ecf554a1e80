#pragma once
// The environment map of the classic baseline: the scene rendered into the six
// faces of a cube map from a point (the reflector's centre O) by an ordinary
// engine/render Renderer of the face size, then copied into an RGBA32F cube.
//
// Face orientation: Vulkan's cube layout (layers +X, -X, +Y, -Y, +Z, -Z; face
// coordinates s, t as the spec's table, row 0 at t = 0) is left-handed, while a
// camera image is right-handed. Each face camera looks along the face axis with
// `up` = the direction of increasing t, so its image has s to the right and t
// upwards; the copy into the cube flips rows (vkCmdBlitImage2 with reversed y,
// nearest, same size: an exact copy). cubeFaceCameras documents it in code.
//
// The reflector itself: a closed reflector seen from O inside it is all back
// faces, which the forward pass culls, so it does not hide the scene (it still
// casts its shadows). An open reflector (a bowl) appears in its own map, as the
// reference's reflected rays also see it.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/image.h"
#include "engine/render/renderer.h"
#include "engine/scene/scene.h"

namespace spec::reflection {

// Cameras for the six faces around `center`, 90 degree field of view.
std::array<scene::Camera, 6> cubeFaceCameras(const glm::vec3& center, float znear, float zfar);

struct CubeCapture {
  render::Renderer faceRenderer;  // faceSize x faceSize, reused for all six faces
  gpu::Image cube;                // RGBA32F cube map, mips 1
  uint32_t faceSize = 0;
  gpu::ImageUse cubeUse = gpu::image_use::Undefined;  // its use after the last record
};

// Throws spec::Error for a face size outside 8..4096.
CubeCapture createCubeCapture(const gpu::Context& ctx, VkCommandPool pool,
                              const render::GpuScene& scene, uint32_t faceSize,
                              const render::RendererOptions& options = {});
void destroyCubeCapture(VkDevice device, CubeCapture& capture);

// Records the six faces (shadow + forward each) and the copies, leaving the
// cube ready for fragment-shader sampling (capture.cubeUse = FragmentSampled).
// Must be recorded outside any rendering.
void recordCubeCapture(VkCommandBuffer cmd, CubeCapture& capture, const glm::vec3& center,
                       float znear, float zfar);

}  // namespace spec::reflection

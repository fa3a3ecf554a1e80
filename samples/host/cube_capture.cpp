#include "samples/host/cube_capture.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection {

namespace {
// Blits run in the BLIT stage, which image_use's copy uses do not name.
constexpr gpu::ImageUse kBlitSource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                    VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
constexpr gpu::ImageUse kBlitDestination{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                         VK_PIPELINE_STAGE_2_BLIT_BIT,
                                         VK_ACCESS_2_TRANSFER_WRITE_BIT};
}  // namespace

std::array<scene::Camera, 6> cubeFaceCameras(const glm::vec3& center, float znear, float zfar) {
  std::array<scene::Camera, 6> cameras;
  for (uint32_t face = 0; face < 6; ++face) {
    const glm::vec3 middle = cubeFaceDirection(face, 0.5f, 0.5f);
    // Up along increasing t: the image then has s to the right and t upwards,
    // and the copy flips its rows into the cube's t-down layout.
    const glm::vec3 increasingT = cubeFaceDirection(face, 0.5f, 1.0f) - middle;
    scene::Camera& camera = cameras[face];
    camera.name = "cube face " + std::to_string(face);
    camera.eye = center;
    camera.target = center + glm::normalize(middle);
    camera.up = glm::normalize(increasingT);
    camera.yfovDegrees = 90.0f;
    camera.znear = znear;
    camera.zfar = zfar;
  }
  return cameras;
}

CubeCapture createCubeCapture(const gpu::Context& ctx, VkCommandPool pool,
                              const render::GpuScene& scene, uint32_t faceSize,
                              const render::RendererOptions& options) {
  if (faceSize < 8 || faceSize > 4096)
    fail("environment map face size", std::to_string(faceSize) + " outside 8..4096");
  CubeCapture capture;
  capture.faceSize = faceSize;
  capture.faceRenderer = render::createRenderer(ctx, pool, scene, faceSize, faceSize, options);
  try {
    capture.cube = gpu::createCubeImage(ctx, faceSize, render::kColorFormat,
                                        VK_IMAGE_USAGE_SAMPLED_BIT);
  } catch (...) {
    render::destroyRenderer(ctx.device, capture.faceRenderer);
    throw;
  }
  return capture;
}

void destroyCubeCapture(VkDevice device, CubeCapture& capture) {
  render::destroyRenderer(device, capture.faceRenderer);
  if (capture.cube.image) gpu::destroyImage(device, capture.cube);
  capture = CubeCapture{};
}

void recordCubeCapture(VkCommandBuffer cmd, CubeCapture& capture, const glm::vec3& center,
                       float znear, float zfar) {
  const std::array<scene::Camera, 6> cameras = cubeFaceCameras(center, znear, zfar);
  render::FrameTargets& face = capture.faceRenderer.targets;
  // The whole cube is rewritten: its previous content is discarded.
  const gpu::ImageUse discard{VK_IMAGE_LAYOUT_UNDEFINED, capture.cubeUse.stage,
                              capture.cubeUse.access};
  gpu::transitionImage(cmd, capture.cube.image, VK_IMAGE_ASPECT_COLOR_BIT, discard,
                       kBlitDestination);
  const int32_t size = int32_t(capture.faceSize);
  for (uint32_t f = 0; f < 6; ++f) {
    render::recordFrame(cmd, capture.faceRenderer, cameras[f]);
    gpu::transitionImage(cmd, face.color.image, VK_IMAGE_ASPECT_COLOR_BIT, face.colorUse,
                         kBlitSource);
    face.colorUse = kBlitSource;

    VkImageBlit2 region{VK_STRUCTURE_TYPE_IMAGE_BLIT_2};
    region.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[0] = {0, size, 0};  // rows reversed: see cube_capture.h
    region.srcOffsets[1] = {size, 0, 1};
    region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, f, 1};
    region.dstOffsets[0] = {0, 0, 0};
    region.dstOffsets[1] = {size, size, 1};
    VkBlitImageInfo2 blit{VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2};
    blit.srcImage = face.color.image;
    blit.srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    blit.dstImage = capture.cube.image;
    blit.dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    blit.regionCount = 1;
    blit.pRegions = &region;
    blit.filter = VK_FILTER_NEAREST;
    vkCmdBlitImage2(cmd, &blit);
  }
  gpu::transitionImage(cmd, capture.cube.image, VK_IMAGE_ASPECT_COLOR_BIT, kBlitDestination,
                       gpu::image_use::FragmentSampled);
  capture.cubeUse = gpu::image_use::FragmentSampled;
}

}  // namespace spec::reflection

#pragma once
// The lit forward pass: every instance drawn once into the frame targets with
// emissive + direct light from every light (shared/shading.h's brdfCosine and
// lightIrradiance) times its shadow-map visibility. No ambient, background 0.
//
// Faces: closed meshes (see isClosedMesh) are drawn with back-face culling.
// Open meshes (planes, cards) are drawn two-sided and a back face is shaded
// with its normal negated (gl_FrontFacing), i.e. turned towards the viewer,
// as the reference shades every triangle. Instances with a mirroring
// transform (negative determinant) get a pipeline with clockwise front faces,
// so culling and gl_FrontFacing keep their meaning.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/render/frame_targets.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/shadow_pass.h"
#include "shared/render_types.h"

namespace spec::render {

// One draw: an instance with the pipeline variant and material set it needs.
struct ForwardDraw {
  uint32_t instance = 0;
  uint32_t variant = 0;  // index into ForwardPass::pipelines
  uint32_t material = 0;
};

struct ForwardPass {
  VkDescriptorSetLayout sceneSetLayout = VK_NULL_HANDLE;    // set 0
  VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;  // set 1
  VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
  VkDescriptorSet sceneSet = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> materialSets;  // per material: its base colour texture
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  // Variant = 2 * closed + mirrored; only the variants some instance uses are
  // created, the rest stay null.
  std::array<VkPipeline, 4> pipelines{};
  std::vector<ForwardDraw> draws;  // one per instance with triangles
  // Instances whose world bounds lie wholly outside the view frustum are not
  // drawn (RendererOptions::cullOutsideView).
  bool cullOutsideView = true;
};

ForwardPass createForwardPass(const gpu::Context& ctx, const GpuScene& scene,
                              const ShadowPass& shadows);
void destroyForwardPass(VkDevice device, ForwardPass& pass);

// Clears and draws the targets (discarding their content; their current uses
// in `targets` say what to wait for) and leaves them in the attachment uses of
// FrameTargets, which it writes back into `targets`. The shadow maps must be
// drawn already (recordShadowPass). Instances are drawn roughly front to back
// (by the far side of their bounds from the eye) so early depth tests skip
// most hidden fragments: lavapipe pays for every fragment it shades.
// Returns the number of instances drawn.
uint32_t recordForwardPass(VkCommandBuffer cmd, const ForwardPass& pass, const GpuScene& scene,
                           FrameTargets& targets, const gpu_shared::FrameData& frame);

// False when the box lies wholly outside one clip plane of `viewProjection`
// (Vulkan clip space, 0 <= z <= w); true when it may be seen.
bool boxMayBeVisible(const glm::mat4& viewProjection, const WorldBounds& box);

}  // namespace spec::render

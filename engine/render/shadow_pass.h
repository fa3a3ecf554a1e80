#pragma once
// Shadow maps for every light of a GpuScene, in ONE D32_SFLOAT 2D-array image
// (layers as planned by shadow_frusta.h: 1 per directional or narrow spot
// light, 6 cube faces per point or wide spot light), drawn by a Renderer's
// first frame (or every frame, see RendererOptions).
//
// Depth: every triangle is drawn without culling (the reference treats every
// triangle as a two-sided occluder), with a slope-scaled depth bias.
// Lookup (forward_lit.frag): a sampler2DArrayShadow with LESS_OR_EQUAL compare
// and bilinear filtering, so each tap is a 2x2 PCF; 2r x 2r such taps one
// texel apart, centred on the point (r = ShadowSettings::filterRadius,
// default 1: 4 taps filtering 3x3 texels with tent weights), which gives a
// penumbra about 2r + 1 texels wide. Default resolution 1024^2 per layer.
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/render/gpu_scene.h"
#include "engine/lighting/shadow_frusta.h"

namespace spec::render {

// The frusta are engine/lighting's; the renderer's settings and plan are theirs.
using lighting::boxMayReachLayer;
using lighting::planShadows;
using lighting::ShadowPlan;
using lighting::ShadowSettings;

struct ShadowPass {
  ShadowSettings settings;
  ShadowPlan plan;
  // max(1, layer count) layers: with no shadowed light one cleared layer still
  // backs the forward pass's descriptor. `depth.view` is the 2D-array view of
  // the depth aspect, for sampling; layerViews are the per-layer attachments.
  gpu::Image depth;
  std::vector<VkImageView> layerViews;
  VkSampler compareSampler = VK_NULL_HANDLE;
  gpu::Buffer lightShadows;   // LightShadow per light (STORAGE)
  gpu::Buffer layerMatrices;  // mat4 per layer (STORAGE)

  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

// The image's use after recordShadowPass: sampled by the forward pass's
// fragment shader (SHADER_READ_ONLY_OPTIMAL).
ShadowPass createShadowPass(const gpu::Context& ctx, VkCommandPool pool, const GpuScene& scene,
                            const ShadowSettings& settings);
void destroyShadowPass(VkDevice device, ShadowPass& pass);

// Draws every layer, each with the instances whose world bounds may reach it
// (boxMayReachLayer). The depth image is discarded first (its previous use must
// have been the forward pass's fragment reads, or nothing) and left ready for
// fragment-shader sampling. Needed once per GpuScene (see RendererOptions).
void recordShadowPass(VkCommandBuffer cmd, const ShadowPass& pass, const GpuScene& scene);

}  // namespace spec::render

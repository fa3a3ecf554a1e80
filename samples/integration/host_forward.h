#pragma once
// The host's forward pass: its own pipeline (its vertex layout, its shading,
// dynamic rendering into its RGBA16F colour and its depth target), drawing
// the instances of one frame, lit by its frame uniforms (binding 0) and shadowed
// by its shadow map (binding 1). Nothing here knows of reflections.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "samples/integration/host_geometry.h"

namespace spec::integration {

constexpr uint32_t kMaxHostLights = 4;

// std140 twin of shaders/host_frame.glsl's HostFrame.
struct HostLight {
  glm::vec4 positionKind;    // w: 0 point, 1 directional
  glm::vec4 directionRange;
  glm::vec4 colorIntensity;
  glm::mat4 shadowMatrix;
  glm::vec4 shadow;          // x layer, y texel size, z 1: shadowed
};
struct HostFrameUniforms {
  glm::mat4 viewProjection;
  glm::vec4 eye;
  glm::uvec4 lightCount;
  HostLight lights[kMaxHostLights];
};

// One draw: a mesh of the host's geometry with its transform and material.
struct HostDraw {
  uint32_t mesh = 0;
  glm::mat4 model{1.0f};
  glm::vec4 baseColor{1.0f};
  float metallic = 0.0f;
  float roughness = 1.0f;
};

struct HostForward {
  VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

HostForward createHostForward(VkDevice device, VkFormat colorFormat, VkFormat depthFormat);
void destroyHostForward(VkDevice device, HostForward& forward);

// Draws into `color` and `depth`, which must be in COLOR_ATTACHMENT_OPTIMAL and
// DEPTH_(STENCIL_)ATTACHMENT_OPTIMAL; clears both (depth to 1, LESS test).
void recordHostForward(VkCommandBuffer cmd, const HostForward& forward, VkDescriptorSet frameSet,
                       const HostGeometry& geometry, const std::vector<HostDraw>& draws,
                       VkImageView color, VkImageView depth, VkExtent2D extent);

}  // namespace spec::integration

#pragma once
// The host's shadow maps: one orthographic layer per directional light, drawn
// every frame (the objects move) into the frame slot's D32_SFLOAT array, read
// by the host's forward pass and handed to the reflection module for the
// reflected scene. A sample host's fit: one fixed square around the scene
// (moving_scene.h's kSceneRadius), no cascades.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "samples/integration/host_geometry.h"

namespace spec::integration {

constexpr VkFormat kHostShadowFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kHostShadowResolution = 1024;

struct HostShadowPass {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkSampler compareSampler = VK_NULL_HANDLE;  // linear, LESS_OR_EQUAL, clamp to edge
};

HostShadowPass createHostShadowPass(VkDevice device);
void destroyHostShadowPass(VkDevice device, HostShadowPass& pass);

// World -> Vulkan clip of a directional light's layer; `texelSize` gets the
// world size of one shadow texel.
glm::mat4 directionalShadowMatrix(glm::vec3 direction, float& texelSize);

// One layer per matrix, each drawn through its own view in `layerViews`
// (DEPTH_ATTACHMENT_OPTIMAL, cleared to 1): every instance of `scene`.
void recordHostShadows(VkCommandBuffer cmd, const HostShadowPass& pass, const HostGeometry& geometry,
                       const scene::Scene& scene, const std::vector<glm::mat4>& matrices,
                       const std::vector<VkImageView>& layerViews);

}  // namespace spec::integration

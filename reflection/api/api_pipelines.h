#pragma once
// The host-API passes' descriptor layouts and pipelines, created once per
// context for the host's colour format and the module's depth-stencil format.
// Internal to reflection/api.
#include "engine/gpu/pipeline.h"
#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"

namespace spec::reflection::api {

inline constexpr VkFormat kReflectionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kBackDepthFormat = VK_FORMAT_D32_SFLOAT;
// A mesh reflector's cube map of (r, grad r) and the depth its faces are drawn with.
inline constexpr VkFormat kCubeBuildColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kCubeBuildDepthFormat = VK_FORMAT_D32_SFLOAT;
// A split mesh reflector's patch cube (reflector_patches.h), drawn with it.
inline constexpr VkFormat kPatchCubeFormat = VK_FORMAT_R32_UINT;
// host_cube_raster.glsl's push constants: origin, face, near plane, face
// size, whether the patch cube is written.
inline constexpr uint32_t kCubeBuildPushBytes = 7 * sizeof(uint32_t);

// The reflected scene's fixed state, shaders left out (its own pass and the
// edge pass's extra triangles draw with it): the module's reflection target,
// depth from |PV| tested LESS, only where the stencil is 1 (never written;
// the reflected scene's own pipelines take the reference per draw, a patch's
// value in a shared pass, patch_pass.h), and no culling (reflection reverses
// orientation, and open meshes are two-sided).
gpu::GraphicsPipelineDesc reflectedSceneState(VkPipelineCache cache, VkFormat depthStencilFormat);

// Every object with `callbacks` (the host's, or null), kept for destroyPipelines.
Pipelines createPipelines(VkDevice device, VkPipelineCache cache, VkFormat colorFormat,
                          VkFormat depthStencilFormat, SpecularMaskSource maskSource,
                          const VkAllocationCallbacks* callbacks);
void destroyPipelines(VkDevice device, Pipelines& pipelines);

}  // namespace spec::reflection::api

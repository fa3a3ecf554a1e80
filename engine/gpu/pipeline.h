#pragma once
// Pipeline layouts, compute pipelines and graphics pipelines for dynamic
// rendering (no render-pass objects). Viewport and scissor are always dynamic
// state: set them with vkCmdSetViewport / vkCmdSetScissor (or setViewport
// below) before drawing. Everything else is baked from the description, but
// the stencil reference where it asks for vkCmdSetStencilReference.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

VkPipelineLayout createPipelineLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayout> setLayouts,
                                      std::span<const VkPushConstantRange> pushConstants = {},
                                      const VkAllocationCallbacks* callbacks = nullptr);

VkPipeline createComputePipeline(VkDevice device, VkPipelineLayout layout, VkShaderModule shader,
                                 const VkSpecializationInfo* specialization = nullptr,
                                 const char* entryPoint = "main",
                                 VkPipelineCache cache = VK_NULL_HANDLE,
                                 const VkAllocationCallbacks* callbacks = nullptr);

enum class BlendMode {
  Off,
  Alpha,     // src * a + dst * (1 - a)
  Additive,  // src + dst
};

struct GraphicsPipelineDesc {
  VkShaderModule vertexShader = VK_NULL_HANDLE;
  VkShaderModule fragmentShader = VK_NULL_HANDLE;  // may stay null for depth/stencil-only passes
  const VkSpecializationInfo* vertexSpecialization = nullptr;
  const VkSpecializationInfo* fragmentSpecialization = nullptr;

  std::vector<VkVertexInputBindingDescription> vertexBindings;      // empty: vertex pulling
  std::vector<VkVertexInputAttributeDescription> vertexAttributes;

  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;

  bool depthTest = true;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;

  bool depthBias = false;  // constant + slope-scaled, e.g. for shadow maps
  float depthBiasConstant = 0.0f;
  float depthBiasSlope = 0.0f;
  float depthBiasClamp = 0.0f;

  bool stencilTest = false;
  VkStencilOpState stencilFront{};  // masks and ops are static
  VkStencilOpState stencilBack{};
  // The reference too, unless this is set: then each draw uses the last
  // vkCmdSetStencilReference recorded after the pipeline was bound.
  bool dynamicStencilReference = false;

  std::vector<VkFormat> colorFormats;  // one per colour attachment
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  VkFormat stencilFormat = VK_FORMAT_UNDEFINED;  // the same format as depth for D32_SFLOAT_S8_UINT
  BlendMode blend = BlendMode::Off;              // applied to every colour attachment
  bool colorWrite = true;                        // false: attachments bound but not written
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineCache cache = VK_NULL_HANDLE;  // optional, e.g. a host engine's
};

// Throws spec::Error for a description that cannot work (no vertex shader,
// no attachment at all, an attribute naming a binding that is not there).
VkPipeline createGraphicsPipeline(VkDevice device, VkPipelineLayout layout,
                                  const GraphicsPipelineDesc& desc,
                                  const VkAllocationCallbacks* callbacks = nullptr);

// A stencil state that compares `reference` with `compareOp` and applies
// `passOp` where it passes (all mask bits on).
VkStencilOpState stencilState(VkCompareOp compareOp, VkStencilOp passOp, uint32_t reference,
                              VkStencilOp failOp = VK_STENCIL_OP_KEEP,
                              VkStencilOp depthFailOp = VK_STENCIL_OP_KEEP);

// Sets a full-extent viewport (Vulkan's y-down convention; the camera's
// projection already accounts for it) and scissor.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace spec::gpu

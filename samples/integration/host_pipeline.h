#pragma once
// The one graphics-pipeline builder of the host's two passes (shadow, forward):
// its vertex layout (HostVertex, binding 0), triangle lists, dynamic viewport
// and scissor, a LESS depth test that writes, dynamic rendering formats.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "samples/integration/host_vulkan.h"

namespace spec::integration {

struct HostPipelineDesc {
  const uint32_t* vertexCode = nullptr;  // SPIR-V
  size_t vertexBytes = 0;
  const uint32_t* fragmentCode = nullptr;  // null: depth only
  size_t fragmentBytes = 0;
  std::vector<VkVertexInputAttributeDescription> attributes;  // of binding 0
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
  bool depthBias = false;  // slope-scaled, for shadow maps
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no colour attachment
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  const char* name = "";  // for the error message
};

VkPipeline createHostPipeline(VkDevice device, VkPipelineLayout layout, const HostPipelineDesc& desc);

}  // namespace spec::integration

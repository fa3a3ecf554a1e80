#pragma once
// What the module needs from a device, checked through the host's
// vkGetInstanceProcAddr (before or after the VkDevice exists). Internal to
// reflection/api; specularQueryRequirements is its public face.
#include <string>

#include "engine/gpu/vulkan_api.h"

namespace spec::reflection::api {

struct RequirementCheck {
  std::string missing;  // empty: everything is there
  VkFormat depthStencilFormat = VK_FORMAT_UNDEFINED;  // the module's own (D32S8 or D24S8)
};

// The formats may be VK_FORMAT_UNDEFINED (not checked).
RequirementCheck checkRequirements(VkInstance instance, VkPhysicalDevice physicalDevice,
                                   PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                   VkFormat colorFormat, VkFormat maskDepthFormat,
                                   VkFormat shadowMapFormat);

extern const char* const kRequiredFeatureNames;
extern const char* const kRequiredFormatFeatureNames;

}  // namespace spec::reflection::api

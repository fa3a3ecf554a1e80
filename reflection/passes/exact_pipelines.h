#pragma once
// The pipelines and descriptor layouts of the exact method's passes (see
// exact_reflections.h for what each pass does). Internal to reflection/passes.
#include <vulkan/vulkan.h>

#include "reflection/passes/exact_reflections.h"

namespace spec::reflection::detail {

inline constexpr VkFormat kBackDepthFormat = VK_FORMAT_D32_SFLOAT;

// Fills the layouts, pipeline layouts and pipelines of `reflections`.
void createExactPipelines(VkDevice device, ExactReflections& reflections);

}  // namespace spec::reflection::detail

#pragma once
// Recording of the exact method's passes, one function per pass (see
// exact_reflections.h for what each does and why). Internal to
// reflection/passes; recordExactReflections calls them in order.
#include <vulkan/vulkan.h>

#include "engine/render/frame_targets.h"
#include "reflection/passes/exact_reflections.h"

namespace spec::reflection::detail {

// Resets the indirect commands and compacts every other instance's triangles
// whose three vertices converged, for every on-screen reflector.
void recordCompaction(VkCommandBuffer cmd, const ExactReflections& r);
// The frontmost back faces of a closed reflector into its depth texture (an
// open one keeps the cleared far depth), left ready for sampling.
void recordBackFaces(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x);
// The stencil mask from the instance ids, then the reflected scene inside it.
void recordReflectedScene(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x);
// mirrorReflectance * reflected radiance added on the reflector's pixels.
void recordComposite(VkCommandBuffer cmd, const ExactReflections& r, const ExactReflector& x,
                     const render::FrameTargets& targets);

}  // namespace spec::reflection::detail

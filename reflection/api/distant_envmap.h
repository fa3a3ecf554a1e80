#pragma once
// SPECULAR_SKIP_DISTANT_BY_ENVMAP: on a convex sphere mirror, instances far
// enough from it that an environment map from its centre O shows them within
// a pixel of their exact reflections are not solved; they are captured into
// a cube map from O (drawn with the reflected scene's shading,
// host_distant_capture.frag) and looked up on the mirror's pixels that no
// exact reflection covers (host_distant_env.frag). The capture is kept per
// frame slot and recorded again only when something it shows changed. The
// paper's own suggestion (section 6) for what is far away. Internal to
// reflection/api.
#include <cstdint>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"

namespace spec::reflection::api {

struct FramePlan;
struct PlannedReflector;

// The pixel error of the environment map, in pixels, that the rule allows.
inline constexpr float kDistantEnvMapPixels = 1.0f;

struct DistantBudget {
  float switchDistance = 0.0f;  // from O: beyond it the map is within the tolerance
  uint32_t faceSize = 0;        // texels a face side
};

// For a mirror sphere (world centre, radius w) seen from `eye` (outside it)
// with `pixelsPerRadian` the largest density of eye rays on the target, the
// distance from O beyond which the environment map's parallax moves a point's
// reflection by at most `tolerancePixels`, and the face size whose texels are
// no wider than a pixel's footprint (see distant_envmap.cpp).
DistantBudget distantBudget(const glm::vec4& sphere, const glm::vec3& eye, float pixelsPerRadian,
                            float tolerancePixels);

// Marks the instances of `x` (a convex sphere, its solves already set) that
// the map serves, and takes them out of its solves.
void planDistant(const SpecularContext_T& context, const FramePlan& plan, PlannedReflector& x,
                 float pixelsPerRadian);

// After bindFrame: the slot's capture resources and the pipelines, and
// whether each reflector captures again this frame.
void bindDistant(SpecularContext_T& context, FramePlan& plan);

// The capture of reflector `reflector`'s distant instances when it is due
// (outside any rendering), then ready for sampling; false when not due.
bool recordDistantCapture(VkCommandBuffer cmd, SpecularContext_T& context, const FramePlan& plan,
                          uint32_t reflector);

// Inside the reflected scene's rendering, after the exact reflections: the
// map on the mirror's pixels they left empty.
void recordDistantEnvironment(VkCommandBuffer cmd, const SpecularContext_T& context, const FramePlan& plan,
                              uint32_t reflector);

void destroyDistantCapture(const gpu::Context& ctx, DistantCapture& capture);
void destroyDistantPipelines(VkDevice device, DistantPipelines& pipelines);

}  // namespace spec::reflection::api

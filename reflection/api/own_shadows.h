#pragma once
// The module's own shadow pass (SpecularContextDesc::ownShadowMapSize), for a
// host that hands in no shadow maps: each such frame's lights get layers
// planned over ownShadowBounds with engine/lighting's frusta (as the renderer
// plans its own), drawn from the frame's instances (and reflectors without
// one) into the slot's depth array, and sampled by the reflected scene
// exactly as host maps are. Internal to reflection/api.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "engine/lighting/shadow_frusta.h"
#include "reflection/api/api_state.h"

namespace spec::reflection::api {

struct FramePlan;

// The own shadow maps' format; checked as a shadow-map format at creation.
inline constexpr VkFormat kOwnShadowFormat = VK_FORMAT_D32_SFLOAT;

// One frame's own shadow maps: the layers and what is drawn into each.
struct OwnShadowFrame {
  lighting::ShadowPlan plan;  // one LightShadow per light, a matrix per layer
  struct Caster {
    const SpecularMesh_T* mesh = nullptr;
    uint32_t drawEntry = 0;                    // its HostInstance
    VkDescriptorSet meshSet = VK_NULL_HANDLE;  // set by bindFrame
  };
  std::vector<Caster> casters;
  VkDescriptorSet instancesSet = VK_NULL_HANDLE;  // set by bindOwnShadows
};

// Throws ApiError (INVALID_ARGUMENT naming the field) for a map size outside
// 16..8192 or bounds that are not finite, ordered and renderable.
void checkOwnShadowOptions(const SpecularContextDesc& desc);

// The pipeline, when the context asks for own shadows (else nothing).
OwnShadowPass createOwnShadowPass(const SpecularContext_T& context);
void destroyOwnShadowPass(VkDevice device, const VkAllocationCallbacks* callbacks,
                          OwnShadowPass& pass);

// The layers for `frame`'s lights, or nothing: own shadows off, host maps
// given, or no light. Casters are added by planFrame.
std::optional<OwnShadowFrame> planOwnShadows(const SpecularContext_T& context,
                                             const SpecularFrameDesc& frame);

// Sizes the slot's depth array for the plan and allocates its instances set
// (after prepareFrameSlot; the slot's previous frame has finished).
void bindOwnShadows(SpecularContext_T& context, FramePlan& plan, FrameSlot& slot);

// Every layer drawn, then the array ready for fragment-shader sampling.
void recordOwnShadows(VkCommandBuffer cmd, const SpecularContext_T& context, const FramePlan& plan,
                      const FrameSlot& slot);

void destroyOwnShadowMaps(const gpu::Context& ctx, OwnShadowMaps& maps);

}  // namespace spec::reflection::api

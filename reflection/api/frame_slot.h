#pragma once
// The per-frame-slot resources of a context: sized for the frame being
// recorded in that slot (grown when needed, which is safe because the host
// guarantees the slot's previous frame has finished). Internal to reflection/api.
#include <cstdint>

#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"

namespace spec::reflection::api {

struct SlotNeeds {
  VkExtent2D extent{0, 0};
  uint32_t reflectors = 0;      // on screen or not: one SlotReflector each
  uint32_t worldVertices = 0;   // all instances' vertices
  uint32_t indices = 0;         // all instances' indices
  uint32_t edgeVertices = 0;    // all instances' extra vertex slots (0: edges off)
  uint32_t instances = 0;       // host instances (indirect commands)
  uint32_t drawn = 0;           // HostInstance entries: instances + reflectors
  uint32_t lights = 0;
  uint32_t shadowLayers = 0;
  uint32_t meshSets = 0;        // distinct mesh descriptor sets this frame
  uint32_t textureSets = 0;     // distinct base colour sets this frame
};

// Makes `slot` big enough for `needs` and resets its descriptor pool (every
// set of the slot is allocated anew each frame).
void prepareFrameSlot(const SpecularContext_T& context, FrameSlot& slot, const SlotNeeds& needs);

void destroyFrameSlot(const gpu::Context& ctx, FrameSlot& slot);

}  // namespace spec::reflection::api

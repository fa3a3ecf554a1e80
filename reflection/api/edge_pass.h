#pragma once
// The edge pass: the reflected triangles clipped where their reflection ends
// and subdivided where their edges' reflections curve away from the chords
// (shaders/host/host_edges.glsl), and the draw of the extra triangles it
// writes (host_reflected_edges.vert). Internal to reflection/api.
#include <cstdint>
#include <functional>
#include <vector>

#include <vulkan/vulkan.h>

#include "reflection/api/api_state.h"
#include "shared/host_api.h"

namespace spec::reflection::api {

struct FramePlan;
struct PlannedReflector;

// desc's edge fields, checked (ApiError INVALID_ARGUMENT naming the field).
EdgeOptions edgeOptions(const SpecularContextDesc& desc);

// The extra vertex slots an instance with `indexCount` indices gets.
uint64_t edgeSlots(uint32_t indexCount);

// The pass's layouts, made with the context (its pipelines come later).
void createEdgeLayouts(SpecularContext_T& context);
void destroyEdgePipelines(VkDevice device, EdgePipelines& pipelines);

// One reflector's sets in one frame.
struct EdgeSets {
  VkDescriptorSet pass = VK_NULL_HANDLE;
  VkDescriptorSet cube = VK_NULL_HANDLE;
  VkDescriptorSet draw = VK_NULL_HANDLE;
};

// The pass's pipelines that `plan`'s reflectors need and that are not made
// yet, appended to `tasks` as independent tasks that make them (planFrame runs
// them at once with the solver's).
void addMissingEdgePipelines(SpecularContext_T& context, const FramePlan& plan,
                             std::vector<std::function<void()>>& tasks);

// After bindFrame: each reflector's sets, parameters and initial draws.
// Empty when the edges are the paper's.
std::vector<EdgeSets> bindEdges(SpecularContext_T& context, const FramePlan& plan);

// Copies the initial extra draws (before the barrier that precedes the pass).
void recordEdgeDrawReset(VkCommandBuffer cmd, const SpecularContext_T& context,
                         const FramePlan& plan, uint32_t reflector);

// The pass over every other instance's triangles, in place of the compaction.
void recordEdgePass(VkCommandBuffer cmd, const SpecularContext_T& context, const FramePlan& plan,
                    uint32_t reflector, const EdgeSets& sets);

// The extra triangles, inside the reflected-scene rendering after the
// compacted ones, with the reflected scene's push constant and sets 0-2 as
// the compacted draws bind them, where the stencil holds `stencilReference`.
void recordEdgeDraws(VkCommandBuffer cmd, const SpecularContext_T& context, const FramePlan& plan,
                     uint32_t reflector, const EdgeSets& sets, const gpu_shared::HostDrawPush& push,
                     uint32_t stencilReference);

}  // namespace spec::reflection::api

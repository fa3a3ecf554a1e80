#pragma once
// Several reflections on a concave analytic mirror (SpecularContextDesc::
// severalReflections, shared/solver_second.h): seen from inside, a sphere or
// ellipsoid shows a vertex at two or more points, and the solver's one start
// finds one. Each such reflector on screen gets a second planned entry with
// its own buffers: solved after the first from the first's answers (each
// vertex's result copied over, then the second-image solve, which leaves no
// reflection where it finds only the first again), compacted and cut by the
// edge pass like any entry, and drawn inside the first entry's
// reflected-scene pass, with the same mask and into the same depth: both
// write L / (L + depthScale) with L = |PV| and the reflector's scale, and
// every scene point on a mirror pixel's reflected ray reflects at that pixel
// in exactly one of the images, so the depth test keeps the nearest surface
// along the ray whichever image it belongs to. The back faces, the
// composite and the host's solver results are the first entry's. Internal to
// reflection/api.
#include <cstdint>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"
#include "reflection/api/patch_pass.h"

namespace spec::reflection::api {

struct FramePlan;

// In planFrame, before its pipelines are prepared: with severalReflections,
// each concave analytic reflector on screen gets its second entry (appended),
// and saddles of its first solve count as reflections (SPEC_SOLVER_SADDLE_REFLECTS).
void addSecondImages(const SpecularContext_T& context, FramePlan& plan);

// The second entries drawn in entry `first`'s reflected-scene pass.
std::vector<uint32_t> secondImagesOf(const FramePlan& plan, uint32_t first);

// After the first solves (their writes made visible to compute): each second
// entry that solves now gets its first's results over the solved runs, then
// its solve (SPEC_SOLVER_SECOND_IMAGE), recorded through `solveWhere`.
// Nothing when the plan has no second entry.
void recordSecondImageSolves(VkCommandBuffer cmd, const SpecularContext_T& context, const FramePlan& plan,
                             const SolvedRuns& runs, const SolveWhere& solveWhere);

}  // namespace spec::reflection::api

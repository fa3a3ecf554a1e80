#pragma once
// The frame side of several reflections per vertex (reflector_patches.h): a
// reflector whose shape is split is planned as one internal reflector per
// patch, each with its own buffers, solve, edge pass, mask and composite.
// Patch 0 (the largest) is solved first, from the solver's arc start. Then a
// pass writes every vertex's start for each other patch as a warm start:
// patch 0's answer where it lies on the patch, else the patch's candidate
// whose normal is nearest the half vector of E and V (a vertex with no
// candidate within 25 degrees is skipped). Patch 0 is solved again with the
// others: its answer kept where it converged on patch 0, else from patch 0's
// candidates (the arc start can end on another patch's reflection while the
// vertex also reflects on patch 0). Each is solved from there, and a pass
// turns an answer outside its patch (by the patch cube, one texel of slack),
// or one that ran out of iterations (at a crease), into no reflection. The
// mask of a patch draws only its triangles (with an id mask, where it is the
// frontmost patch, and then the patches share one reflected-scene pass and
// one composite). Internal to reflection/api.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"

namespace spec::reflection::api {

struct FramePlan;
struct PlannedReflector;

// After planFrame: each split reflector on screen becomes its patch 0, and
// its other patches are appended to plan.reflectors (after the host's), with
// SPECULAR_SKIP_PATCH_UNREACHABLE only those that may face the eye, each
// solving only the instances it may show (patch_reach.h).
void addPatchReflectors(const SpecularContext_T& context, FramePlan& plan);

// After planTemporalReuse: the patches' sets (per planned reflector, null
// for the unsplit).
std::vector<VkDescriptorSet> bindPatches(SpecularContext_T& context, FramePlan& plan);

// The world-vertex ranges [first, end) a reflector solves.
using SolvedRuns = std::function<std::vector<std::pair<uint32_t, uint32_t>>(const PlannedReflector&)>;
// Records the solves of the reflectors that solve now and `which` selects,
// with `flags` (SPEC_SOLVER_WARM_*) added to their parameters and at most
// `maxIterations` iterations (0: the context's).
using SolveWhere = std::function<void(const std::function<bool(const PlannedReflector&)>& which, uint32_t flags,
                                      uint32_t maxIterations)>;

// After the first solve of every reflector that is not a later patch (its
// writes made visible): the starts, every patch's solve, then the filters,
// each step after a barrier, and a barrier after the last (for results to
// world). Nothing when no reflector is split.
void recordPatchSolves(VkCommandBuffer cmd, SpecularContext_T& context, const FramePlan& plan,
                       const std::vector<VkDescriptorSet>& sets, const SolvedRuns& runs,
                       const SolveWhere& solveWhere);

// The entries of plan.reflectors that are patches of entry `first`'s
// reflector (`first`, its patch 0, then its later patches).
std::vector<uint32_t> patchEntries(const FramePlan& plan, uint32_t first);

// With an id mask, a split reflector's patches share its patch 0's passes:
// each pixel of the mask belongs to the one patch that is the reflector's
// frontmost surface there, so the stencil can hold which (1 + the patch, 0
// where the frontmost patch is not planned), each patch's reflected scene
// is drawn where the stencil holds its value, and one composite of the whole
// mesh adds them all. Inside the reflected-scene rendering of patch 0 (entry
// `first`), with the draw sets and push constant bound, in place of the
// full-screen mask from ids: every patch's triangles, depth tested, writing
// its value where the id is the reflector's, then the depth cleared over the
// render area (the reflector's screen rectangle) for the reflected scene.
void recordPatchMaskFromIds(VkCommandBuffer cmd, SpecularContext_T& context, const FramePlan& plan,
                            uint32_t first);

}  // namespace spec::reflection::api

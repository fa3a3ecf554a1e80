#pragma once
// Temporal reuse across a frame slot's frames (SpecularContextDesc::warmStart
// and reuseStaticSolutions): per on-screen reflector, whether the slot's last
// solution stands as it is (nothing that affects it changed), or whether its
// answers are still a valid start (same vertex numbering, the eye moved
// little; the per-vertex test runs on the GPU). Internal to reflection/api.
#include "reflection/api/api_state.h"
#include "reflection/api/frame_plan.h"

namespace spec::reflection::api {

// Sets each on-screen reflector's reuseSolution, trackMotion and solver
// flags from the slot's SolvedInputs. Call after bindFrame (which may grow,
// and so replace, the slot's buffers).
void planTemporalReuse(const SpecularContext_T& context, FramePlan& plan);

// Records this frame's inputs as the slot's last solve of each on-screen
// reflector.
void rememberSolves(SpecularContext_T& context, const FramePlan& plan);

}  // namespace spec::reflection::api

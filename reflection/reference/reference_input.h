#pragma once
// Checks of what renderReference reads besides the geometry (which
// EmbreeScene checks while baking): options, camera, lights, materials and
// textures. Each failure is one spec::Error line naming the input.
#include "engine/scene/scene.h"
#include "reflection/reference/reference_renderer.h"

namespace spec::reference {

void validateReferenceInput(const scene::Scene& scene, const scene::Camera& camera,
                            const ReferenceOptions& options);

}  // namespace spec::reference

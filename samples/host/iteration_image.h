#pragma once
// The solver's cost made visible (the paper's figure 3c): each reflected vertex
// splatted at its projected P, coloured by its iteration count. CPU only.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "engine/image/image.h"
#include "engine/scene/scene.h"
#include "shared/solver_types.h"

namespace spec::reflection {

// A blue (1 iteration) -> green -> yellow -> red (maxIterations and more) ramp.
glm::vec3 iterationColor(uint32_t iterations, uint32_t maxIterations);

// Splats every converged result whose P projects into the image as a
// (2 * radius + 1)^2 square of iterationColor, later vertices over earlier ones,
// on `background` (e.g. the rendered frame dimmed; black when empty). Where
// `onlyWhere` is given, only its non-zero pixels are written. Throws spec::Error
// for a zero size, maxIterations 0 or a background of another size.
image::ImageRGBA iterationImage(const scene::Camera& camera, uint32_t width, uint32_t height,
                                std::span<const gpu_shared::SolverResult> results,
                                uint32_t maxIterations, const image::ImageRGBA& background = {},
                                const image::Mask* onlyWhere = nullptr, uint32_t radius = 0);

}  // namespace spec::reflection

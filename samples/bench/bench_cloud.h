#pragma once
// The benchmark's workload: random vertices in a shell of radius 1.05..3
// around a unit sphere, the eye at distance 4, 512x512 with a 45 degree field
// of view (on this workload with 1M vertices, lavapipe on 2 threads, measured
// 2026-12-12: the paper's triangle solver with an edge stop rule took about
// 288 ms and damped Newton with a line search about 122 ms), and the accuracy of
// a solve against the exact reflection.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/solver/ground_truth.h"
#include "shared/solver_types.h"

namespace spec::bench {

inline constexpr uint32_t kImageSize = 512;

scene::Camera benchCamera();
std::vector<glm::vec4> sphereShell(size_t count, uint32_t seed);

struct Accuracy {
  double meanIterations = 0.0;  // over vertices with a visible exact reflection
  double meanErrorPx = 0.0;
  double p99ErrorPx = 0.0;
  double shareOverOnePx = 0.0;  // visible, and not converged or more than 1 px off
};

// The exact reflections on the unit sphere, computed once per cloud.
std::vector<reflection::ExactReflection> sphereTruth(std::span<const glm::vec4> vertices);

Accuracy sphereAccuracy(std::span<const reflection::ExactReflection> truth,
                        std::span<const gpu_shared::SolverResult> results);

}  // namespace spec::bench

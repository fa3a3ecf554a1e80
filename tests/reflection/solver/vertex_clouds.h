#pragma once
// Test scaffolding for the solver: random vertex clouds around a reflector,
// the fixed camera of the measurements (eye at distance 4, 45 degree field of
// view, 512x512), and the reflection error in pixels against the exact answer.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/ground_truth.h"
#include "reflection/solver/reflector_model.h"
#include "shared/solver_types.h"

namespace spec::testing {

inline constexpr uint32_t kImageSize = 512;

scene::Camera measurementCamera();

// `count` vertices at c + rho * d, d uniform on the sphere, rho uniform in
// [inner, outer] times the largest radius, outside the ellipsoid grown by `inner`.
std::vector<glm::vec4> shellCloud(const reflection::Ellipsoid& around, size_t count, float inner, float outer,
                                  uint32_t seed);

// The size of the accuracy clouds: SPECULAR_SOLVER_CLOUD_SIZE or `fallback`.
size_t cloudSize(size_t fallback);

// A tilted ellipsoid with radii 1, 0.7, 0.5 at the origin.
reflection::Ellipsoid tiltedEllipsoid();

using ExactSolver = std::function<reflection::ExactReflection(const glm::dvec3& vertex)>;

struct AccuracyReport {
  size_t vertices = 0;
  size_t visible = 0;         // the exact answer is a visible reflection inside the image
  size_t missed = 0;          // visible, but the solver did not report converged
  size_t spurious = 0;        // not visible (or off screen), yet the solver reported converged
  size_t overOnePixel = 0;    // visible, and missed or more than 1 px from the exact point
  double meanErrorPx = 0.0;   // over visible vertices the solver converged on
  double p99ErrorPx = 0.0;
  double maxErrorPx = 0.0;
  double meanIterations = 0.0;  // over visible vertices
  uint32_t p50Iterations = 0;
  uint32_t p95Iterations = 0;
  uint32_t maxIterations = 0;
  size_t statusCounts[SPEC_SOLVER_STATUS_COUNT] = {};

  double shareOverOnePixel() const { return visible ? double(overOnePixel) / double(visible) : 0.0; }
  std::string summary(const std::string& name) const;
};

// Compares each result with the exact reflection of its vertex, in pixels of
// `camera` at kImageSize x kImageSize.
AccuracyReport compareWithExact(std::span<const glm::vec4> vertices,
                                std::span<const gpu_shared::SolverResult> results, const ExactSolver& exact,
                                const scene::Camera& camera = measurementCamera());

// Solves `cloud` on the CPU for `camera` at kImageSize x kImageSize.
std::vector<gpu_shared::SolverResult> solveCloud(const reflection::ReflectorModel& model,
                                                 std::span<const glm::vec4> cloud, reflection::SolverKind kind,
                                                 const scene::Camera& camera = measurementCamera(),
                                                 uint32_t maxIterations = 24);

}  // namespace spec::testing

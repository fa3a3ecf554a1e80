#include "tests/reflection/solver/vertex_clouds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/camera.h"
#include "reflection/solver/cpu_solver.h"

namespace spec::testing {

scene::Camera measurementCamera() {
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
  camera.target = glm::vec3(0.0f);
  camera.yfovDegrees = 45.0f;
  return camera;
}

std::vector<glm::vec4> shellCloud(const reflection::Ellipsoid& around, size_t count, float inner, float outer,
                                  uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> gaussian;
  const float largest = glm::max(around.radii.x, glm::max(around.radii.y, around.radii.z));
  std::uniform_real_distribution<float> distance(inner * largest, outer * largest);
  std::vector<glm::vec4> cloud;
  cloud.reserve(count);
  while (cloud.size() < count) {
    const glm::vec3 d = glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
    const glm::vec3 p = around.center + distance(random) * d;
    const glm::vec3 local = glm::transpose(around.axes) * (p - around.center) / around.radii;
    if (glm::length(local) >= inner) cloud.emplace_back(p, 1.0f);
  }
  return cloud;
}

size_t cloudSize(size_t fallback) {
  const char* value = std::getenv("SPECULAR_SOLVER_CLOUD_SIZE");
  if (!value) return fallback;
  const long parsed = std::atol(value);
  return parsed > 0 ? size_t(parsed) : fallback;
}

reflection::Ellipsoid tiltedEllipsoid() {
  reflection::Ellipsoid e;
  e.radii = glm::vec3(1.0f, 0.7f, 0.5f);
  e.axes = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.6f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f))));
  return e;
}

namespace {

glm::dvec2 toPixel(const glm::dmat4& viewProjection, const glm::dvec3& point) {
  const glm::dvec4 clip = viewProjection * glm::dvec4(point, 1.0);
  return (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * double(kImageSize);
}

}  // namespace

std::vector<gpu_shared::SolverResult> solveCloud(const reflection::ReflectorModel& model,
                                                 std::span<const glm::vec4> cloud, reflection::SolverKind kind,
                                                 const scene::Camera& camera, uint32_t maxIterations) {
  reflection::SolverOptions options;
  options.kind = kind;
  options.maxIterations = maxIterations;
  const auto params = reflection::makeSolverParams(model, reflection::solverView(camera, kImageSize, kImageSize),
                                                   options, uint32_t(cloud.size()));
  return reflection::solveOnCpu(params, cloud, model.cubeMap.get());
}

AccuracyReport compareWithExact(std::span<const glm::vec4> vertices,
                                std::span<const gpu_shared::SolverResult> results, const ExactSolver& exact,
                                const scene::Camera& camera) {
  const glm::dmat4 viewProjection(scene::projectionMatrix(camera, 1.0f) * scene::viewMatrix(camera));
  AccuracyReport report;
  report.vertices = vertices.size();
  std::vector<double> errors;
  std::vector<uint32_t> iterations;
  double iterationSum = 0.0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const gpu_shared::SolverResult& r = results[i];
    if (r.status < SPEC_SOLVER_STATUS_COUNT) report.statusCounts[r.status]++;
    const reflection::ExactReflection truth = exact(glm::dvec3(glm::vec3(vertices[i])));
    const bool converged = r.status == SPEC_SOLVER_CONVERGED;
    const glm::dvec2 truthPixel = toPixel(viewProjection, truth.point);
    const bool onScreen = truth.visible && truthPixel.x >= 0.0 && truthPixel.y >= 0.0 && truthPixel.x <= double(kImageSize) &&
                          truthPixel.y <= double(kImageSize);
    if (!truth.visible) {
      if (converged) report.spurious++;
      continue;
    }
    if (!onScreen) continue;
    report.visible++;
    iterationSum += r.iterations;
    iterations.push_back(r.iterations);
    report.maxIterations = std::max(report.maxIterations, r.iterations);
    if (!converged) {
      report.missed++;
      report.overOnePixel++;
      continue;
    }
    const double error =
        glm::length(toPixel(viewProjection, glm::dvec3(glm::vec3(r.pointLength))) - truthPixel);
    errors.push_back(error);
    if (!(error <= 1.0)) report.overOnePixel++;
  }
  if (!errors.empty()) {
    double sum = 0.0;
    for (double e : errors) sum += e;
    report.meanErrorPx = sum / double(errors.size());
    std::sort(errors.begin(), errors.end());
    report.p99ErrorPx = errors[std::min(errors.size() - 1, size_t(0.99 * double(errors.size())))];
    report.maxErrorPx = errors.back();
  }
  if (report.visible) {
    report.meanIterations = iterationSum / double(report.visible);
    std::sort(iterations.begin(), iterations.end());
    report.p50Iterations = iterations[iterations.size() / 2];
    report.p95Iterations = iterations[std::min(iterations.size() - 1, size_t(0.95 * double(iterations.size())))];
  }
  return report;
}

std::string AccuracyReport::summary(const std::string& name) const {
  char line[512];
  std::snprintf(line, sizeof(line),
                "%s: %zu vertices, %zu visible; > 1 px: %zu (%.4f%%), missed %zu, spurious %zu; error mean %.4f px, "
                "p99 %.4f px, max %.3f px; iterations mean %.2f, p50 %u, p95 %u, max %u; statuses conv/max/none/inside/invalid/unstable "
                "%zu/%zu/%zu/%zu/%zu/%zu",
                name.c_str(), vertices, visible, overOnePixel, 100.0 * shareOverOnePixel(), missed, spurious,
                meanErrorPx, p99ErrorPx, maxErrorPx, meanIterations, p50Iterations, p95Iterations, maxIterations, statusCounts[0], statusCounts[1],
                statusCounts[2], statusCounts[3], statusCounts[4], statusCounts[5]);
  return line;
}

}  // namespace spec::testing

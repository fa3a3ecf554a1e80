#include "samples/bench/bench_cloud.h"

#include <algorithm>
#include <random>

#include "engine/scene/camera.h"

namespace spec::bench {

scene::Camera benchCamera() {
  scene::Camera camera;
  camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
  camera.target = glm::vec3(0.0f);
  camera.yfovDegrees = 45.0f;
  return camera;
}

std::vector<glm::vec4> sphereShell(size_t count, uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> gaussian;
  std::uniform_real_distribution<float> radius(1.05f, 3.0f);
  std::vector<glm::vec4> cloud(count);
  for (glm::vec4& v : cloud) {
    const glm::vec3 d = glm::normalize(glm::vec3(gaussian(random), gaussian(random), gaussian(random)));
    v = glm::vec4(radius(random) * d, 1.0f);
  }
  return cloud;
}

std::vector<reflection::ExactReflection> sphereTruth(std::span<const glm::vec4> vertices) {
  const glm::dvec3 eye(benchCamera().eye);
  std::vector<reflection::ExactReflection> truth(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i)
    truth[i] = reflection::exactSphereReflection(glm::dvec3(0.0), 1.0, eye, glm::dvec3(glm::vec3(vertices[i])));
  return truth;
}

Accuracy sphereAccuracy(std::span<const reflection::ExactReflection> truths,
                        std::span<const gpu_shared::SolverResult> results) {
  const scene::Camera camera = benchCamera();
  const glm::dmat4 viewProjection(scene::projectionMatrix(camera, 1.0f) * scene::viewMatrix(camera));
  auto toPixel = [&](const glm::dvec3& p) {
    const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
    return (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * double(kImageSize);
  };
  std::vector<double> errors;
  size_t visible = 0, bad = 0;
  double iterations = 0.0;
  for (size_t i = 0; i < truths.size(); ++i) {
    const reflection::ExactReflection& truth = truths[i];
    if (!truth.visible) continue;
    visible++;
    iterations += results[i].iterations;
    if (results[i].status != SPEC_SOLVER_CONVERGED) {
      bad++;
      continue;
    }
    const double error = glm::length(toPixel(glm::dvec3(glm::vec3(results[i].pointLength))) - toPixel(truth.point));
    errors.push_back(error);
    if (!(error <= 1.0)) bad++;
  }
  Accuracy a;
  if (visible == 0) return a;
  a.meanIterations = iterations / double(visible);
  a.shareOverOnePx = double(bad) / double(visible);
  if (!errors.empty()) {
    double sum = 0.0;
    for (double e : errors) sum += e;
    a.meanErrorPx = sum / double(errors.size());
    std::sort(errors.begin(), errors.end());
    a.p99ErrorPx = errors[std::min(errors.size() - 1, size_t(0.99 * double(errors.size())))];
  }
  return a;
}

}  // namespace spec::bench

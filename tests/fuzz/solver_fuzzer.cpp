// libFuzzer target: the solver's C++ twin (the same shared code as the compute
// shader) on arbitrary floats: reflector shape, eye, options and vertices, laid
// out as in solver_fuzz_input.h. The reflector and view go through the checks a
// host goes through (analyticReflector, makeSolverParams); whatever they accept
// is solved for every vertex. Each result must carry a valid status; a result
// that places a reflection (converged, max_iterations, unstable) must be finite;
// invalid_input is for a non-finite or out-of-range vertex, and only for one;
// the shadow exit changes nothing but the iterations of no_reflection vertices.
// On a concave analytic mirror each vertex's second reflection keeps the same
// contract and, where both are placed, is not the first.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "engine/base/error.h"
#include "reflection/solver/cpu_solver.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/reflector_model.h"
#include "tests/fuzz/solver_fuzz_input.h"

namespace {

using spec::fuzz::FuzzReflector;
using spec::fuzz::SolverFuzzHeader;
namespace reflection = spec::reflection;

// The solver refuses points beyond this magnitude.
constexpr float kMaxCoordinate = SPEC_SOLVER_MAX_COORDINATE;

glm::vec3 vec3Of(const float v[3]) { return {v[0], v[1], v[2]}; }

bool isFinite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool solvable(const glm::vec3& x) {
  const glm::vec3 magnitude = glm::abs(x);
  return isFinite(x) && std::max(magnitude.x, std::max(magnitude.y, magnitude.z)) <= kMaxCoordinate;
}

// Unit, orthogonal axes from any four floats (identity when they are not usable).
glm::mat3 axesFrom(const float q[4]) {
  const glm::quat rotation(q[0], q[1], q[2], q[3]);
  const float length = glm::length(rotation);
  if (!std::isfinite(length) || !(length > 1e-6f)) return glm::mat3(1.0f);
  return glm::mat3_cast(rotation / length);
}

glm::vec4 clipFrom(const float c[4]) {
  const glm::vec3 normal(c[0], c[1], c[2]);
  const float length = glm::length(normal);
  if (!std::isfinite(length) || !(length > 1e-6f)) return {0.0f, 0.0f, 0.0f, c[3]};
  return {normal / length, c[3]};
}

const std::shared_ptr<const reflection::ReflectorCubeMap>& fixedCubeMap(FuzzReflector which) {
  static const auto ellipsoid = [] {
    reflection::Ellipsoid shape;
    shape.center = {0.2f, -0.1f, 0.3f};
    shape.radii = {1.0f, 0.6f, 0.8f};
    return std::make_shared<const reflection::ReflectorCubeMap>(
        reflection::buildCubeMap(reflection::analyticReflector(shape, glm::vec3(0.0f)), 16));
  }();
  static const auto revolution = [] {
    reflection::RevolutionProfile profile;
    profile.coefficients = {1.0f, 0.2f, -0.3f, 0.05f};
    return std::make_shared<const reflection::ReflectorCubeMap>(
        reflection::buildCubeMap(profile, glm::vec3(0.0f, 0.5f, 0.0f), 16));
  }();
  return which == FuzzReflector::CubeMapEllipsoid ? ellipsoid : revolution;
}

reflection::ReflectorModel reflectorFrom(const SolverFuzzHeader& h) {
  const auto side = (h.side & 1) ? reflection::MirrorSide::Inside : reflection::MirrorSide::Outside;
  const auto which = FuzzReflector(h.reflector % spec::fuzz::kFuzzReflectorCount);
  reflection::ReflectorModel model;
  if (which == FuzzReflector::Analytic) {
    reflection::Ellipsoid shape;
    shape.center = vec3Of(h.center);
    shape.radii = vec3Of(h.radii);
    shape.axes = axesFrom(h.rotation);
    model = reflection::analyticReflector(shape, vec3Of(h.origin), side);
  } else {
    model = reflection::cubeMapReflector(fixedCubeMap(which), side);
  }
  model.clip = clipFrom(h.clip);
  return model;
}

void require(bool condition, const char* what, const glm::vec3& vertex, const spec::gpu_shared::SolverResult& r) {
  if (condition) return;
  std::fprintf(stderr,
               "solver result breaks its contract: %s\n  vertex (%g, %g, %g) -> status %u, %u iterations, "
               "P (%g, %g, %g), |PV| %g\n",
               what, vertex.x, vertex.y, vertex.z, r.status, r.iterations, r.pointLength.x, r.pointLength.y,
               r.pointLength.z, r.pointLength.w);
  std::abort();
}

float largestCoordinate(const glm::vec3& x) { return glm::max(glm::abs(x).x, glm::max(glm::abs(x).y, glm::abs(x).z)); }

// `solvableParams`: the eye, O and the shape centre are within range (when
// one is not, every vertex is invalid_input); `paramsMagnitude`: the largest
// coordinate among them.
void checkResult(const glm::vec3& vertex, const spec::gpu_shared::SolverResult& r, bool solvableParams,
                 float paramsMagnitude) {
  require(r.status < SPEC_SOLVER_STATUS_COUNT, "status out of range", vertex, r);
  const bool solvableInput = solvableParams && solvable(vertex);
  require(solvableInput || r.status == SPEC_SOLVER_INVALID_INPUT,
          "invalid_input must be reported for every non-finite or out-of-range input", vertex, r);
  // A path whose length overflows float is invalid_input too; that takes
  // coordinates within a few orders of magnitude of the bound.
  require(!solvableInput || r.status != SPEC_SOLVER_INVALID_INPUT ||
              glm::max(largestCoordinate(vertex), paramsMagnitude) > 1.0e-3f * kMaxCoordinate,
          "invalid_input for a vertex well within range", vertex, r);
  const bool placed = r.status == SPEC_SOLVER_CONVERGED || r.status == SPEC_SOLVER_MAX_ITERATIONS ||
                      r.status == SPEC_SOLVER_UNSTABLE;
  if (placed) {
    require(isFinite(glm::vec3(r.pointLength)) && std::isfinite(r.pointLength.w),
            "a placed reflection is not finite", vertex, r);
    require(r.pointLength.w >= 0.0f, "a negative path length", vertex, r);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  SolverFuzzHeader header;
  if (size < sizeof(header)) return -1;  // not a usable input: keep it out of the corpus
  std::memcpy(&header, data, sizeof(header));
  const size_t vertexCount = (size - sizeof(header)) / sizeof(glm::vec3);
  std::vector<glm::vec4> positions(vertexCount);
  for (size_t i = 0; i < vertexCount; ++i) {
    glm::vec3 v;
    std::memcpy(&v, data + sizeof(header) + i * sizeof(glm::vec3), sizeof(glm::vec3));
    positions[i] = glm::vec4(v, 1.0f);
  }

  spec::gpu_shared::SolverParams params;
  reflection::ReflectorModel reflector;
  try {
    reflector = reflectorFrom(header);
    reflection::SolverOptions options;
    options.kind = (header.solver & 1) ? reflection::SolverKind::Rh06 : reflection::SolverKind::Robust;
    options.maxIterations = header.maxIterations;
    options.tolerancePx = header.tolerancePx;
    options.device = reflection::SolverDevice::Cpu;
    const reflection::SolverView view{vec3Of(header.eye), header.pixelsPerRadian};
    params = reflection::makeSolverParams(reflector, view, options, uint32_t(vertexCount));
  } catch (const spec::Error&) {
    return 0;  // refused with a message, as a host would be
  }
  const auto results = reflection::solveOnCpu(params, positions, reflector.cubeMap.get());
  const bool solvableParams =
      solvable(glm::vec3(params.eye)) && solvable(glm::vec3(params.origin)) && solvable(glm::vec3(params.shape));
  const float paramsMagnitude =
      glm::max(largestCoordinate(glm::vec3(params.eye)),
               glm::max(largestCoordinate(glm::vec3(params.origin)), largestCoordinate(glm::vec3(params.shape))));
  for (size_t i = 0; i < vertexCount; ++i)
    checkResult(glm::vec3(positions[i]), results[i], solvableParams, paramsMagnitude);
  // The shadow exit (on by default) only takes vertices that iterating would
  // also find without a reflection: solved without it, every other result is
  // the same to the bit.
  spec::gpu_shared::SolverParams iterating = params;
  iterating.flags &= ~SPEC_SOLVER_SHADOW_EXIT;
  const auto iterated = reflection::solveOnCpu(iterating, positions, reflector.cubeMap.get());
  for (size_t i = 0; i < vertexCount; ++i) {
    const auto& r = results[i];
    const bool exited = r.status == SPEC_SOLVER_NO_REFLECTION && r.iterations == 0 &&
                        (iterated[i].status == SPEC_SOLVER_NO_REFLECTION || iterated[i].status == SPEC_SOLVER_INVALID_INPUT);
    require(exited || std::memcmp(&r, &iterated[i], sizeof(r)) == 0,
            "the shadow exit changed a result that iterating gives", glm::vec3(positions[i]), iterated[i]);
  }
  if (!reflector.cubeMap && reflector.side == reflection::MirrorSide::Inside) {
    spec::gpu_shared::SolverParams second = params;
    second.flags |= SPEC_SOLVER_SADDLE_REFLECTS;
    for (size_t i = 0; i < vertexCount; ++i) {
      const glm::vec3 vertex(positions[i]);
      const auto r = reflection::solveSecondVertexOnCpu(second, vertex, results[i]);
      checkResult(vertex, r, solvableParams, paramsMagnitude);
      // The second keeps more than 1e-5 of the radius from the first, which
      // world-space floats show unless O lies that far beyond the radius.
      const glm::vec3 first(results[i].pointLength), origin(params.origin);
      const float radius = glm::length(first - origin);
      const bool resolvable = 1.0e-5f * radius > 64.0f * FLT_EPSILON * std::max(radius, largestCoordinate(origin));
      require(!(r.status == SPEC_SOLVER_CONVERGED && results[i].status == SPEC_SOLVER_CONVERGED && resolvable) ||
                  glm::vec3(r.pointLength) != first,
              "the second reflection is the first", vertex, r);
    }
  }
  return 0;
}

#include "engine/render/shadow_frusta.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/base/error.h"

namespace spec::render {

namespace {

template <typename Vec3>
std::array<Vec3, 8> corners(Vec3 lo, Vec3 hi) {
  return {Vec3(lo.x, lo.y, lo.z), Vec3(hi.x, lo.y, lo.z), Vec3(lo.x, hi.y, lo.z), Vec3(hi.x, hi.y, lo.z),
          Vec3(lo.x, lo.y, hi.z), Vec3(hi.x, lo.y, hi.z), Vec3(lo.x, hi.y, hi.z), Vec3(hi.x, hi.y, hi.z)};
}

// An up vector not parallel to `forward`.
glm::dvec3 upFor(glm::dvec3 forward) {
  return std::abs(forward.y) < 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(1.0, 0.0, 0.0);
}

// Texels of margin each side so that the 2r x 2r bilinear taps around a point
// inside the frustum read texels that were drawn.
double marginTexels(const ShadowSettings& settings) { return double(settings.filterRadius) + 2.0; }

double largestMagnitude(glm::dvec3 lo, glm::dvec3 hi) {
  const glm::dvec3 m = glm::max(glm::abs(lo), glm::abs(hi));
  return std::max({m.x, m.y, m.z});
}

// The float spacing at the scene's farthest coordinate: the GPU transforms
// world positions in float, so depths it computes there are this far off.
double worldRounding(glm::dvec3 lo, glm::dvec3 hi) {
  return largestMagnitude(lo, hi) * double(std::numeric_limits<float>::epsilon());
}

// The fits run in double: the bounds' corners, the light's view of them and
// the depth range are exact to far below float's resolution, and only the
// final matrix rounds to float.
glm::mat4 orthographicFit(glm::dvec3 direction, glm::dvec3 lo, glm::dvec3 hi, const ShadowSettings& settings,
                          float& texelSize) {
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), 1.0e-3);
  const glm::dmat4 view = glm::lookAtRH(centre - direction * (2.0 * radius), centre, upFor(direction));
  glm::dvec3 vlo(std::numeric_limits<double>::max()), vhi(std::numeric_limits<double>::lowest());
  for (const glm::dvec3& corner : corners(lo, hi)) {
    const glm::dvec3 p = glm::dvec3(view * glm::dvec4(corner, 1.0));
    vlo = glm::min(vlo, p);
    vhi = glm::max(vhi, p);
  }
  // Square texels over the larger side, grown by the filter margin.
  const double halfSide = 0.5 * std::max({vhi.x - vlo.x, vhi.y - vlo.y, 2.0e-3});
  const double resolution = double(settings.resolution);
  const double grown = halfSide * resolution / (resolution - 2.0 * marginTexels(settings));
  const glm::dvec2 mid = 0.5 * (glm::dvec2(vlo) + glm::dvec2(vhi));
  texelSize = float(2.0 * grown / resolution);
  // Beyond the bounds by a hundredth of the radius, and by more than the GPU's
  // float rounding of the scene's depths, so no caster is clipped.
  const double depthMargin = std::max(0.01 * radius, 16.0 * worldRounding(lo, hi));
  // View space looks down -Z: near is -max z, far is -min z.
  const glm::dmat4 projection = glm::orthoRH_ZO(mid.x - grown, mid.x + grown, mid.y - grown, mid.y + grown,
                                                -vhi.z - depthMargin, -vlo.z + depthMargin);
  return glm::mat4(projection * view);
}

// Near and far planes for a perspective layer at `eye` that must hold the bounds.
glm::dvec2 depthRange(glm::dvec3 eye, glm::dvec3 lo, glm::dvec3 hi) {
  double farthest = 0.0;
  for (const glm::dvec3& corner : corners(lo, hi)) farthest = std::max(farthest, glm::length(corner - eye));
  const double farPlane = std::max(farthest * 1.01 + 16.0 * worldRounding(lo, hi), 1.0e-2);
  const double toBox = glm::length(glm::clamp(eye, lo, hi) - eye);
  const double nearPlane = std::max(0.9 * toBox, 1.0e-3 * farPlane);
  return {nearPlane, farPlane};
}

glm::mat4 perspectiveLayer(glm::dvec3 eye, glm::dvec3 forward, glm::dvec3 up, double tanHalf, glm::dvec2 range) {
  const glm::dmat4 view = glm::lookAtRH(eye, eye + forward, up);
  const glm::dmat4 projection = glm::perspectiveRH_ZO(2.0 * std::atan(tanHalf), 1.0, range.x, range.y);
  return glm::mat4(projection * view);
}

// tan(half angle) grown so the filter margin lies outside `tanHalf`.
double widened(double tanHalf, const ShadowSettings& settings) {
  const double resolution = double(settings.resolution);
  return tanHalf * resolution / (resolution - 2.0 * marginTexels(settings));
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

}  // namespace

void checkRenderableBounds(glm::vec3 boundsMin, glm::vec3 boundsMax) {
  const glm::dvec3 lo(boundsMin), hi(boundsMax);
  const double farthest = largestMagnitude(lo, hi);
  if (!(farthest <= double(kMaxRenderCoordinate)))
    fail("scene bounds", "coordinates up to " + scientific(farthest) + " exceed what float32 can render (|x| <= " +
                             scientific(kMaxRenderCoordinate) + ")");
  const double size = glm::length(hi - lo);
  const double spacing = worldRounding(lo, hi);
  if (size > 0.0 && spacing > size / kMinRenderFeatures)
    fail("scene bounds", "at " + scientific(farthest) + " from the origin float32 resolves " + scientific(spacing) +
                             ", more than 1/" + scientific(kMinRenderFeatures) + " of the scene's size " +
                             scientific(size) + " (move the scene towards the origin)");
}

ShadowPlan planShadows(const std::vector<gpu_shared::LightData>& lights, glm::vec3 boundsMin,
                       glm::vec3 boundsMax, const ShadowSettings& settings) {
  if (settings.resolution < 16)
    fail("shadow settings", "resolution " + std::to_string(settings.resolution) + " below 16");
  if (settings.filterRadius > 4)
    fail("shadow settings", "filter radius " + std::to_string(settings.filterRadius) + " over 4");

  checkRenderableBounds(boundsMin, boundsMax);
  const glm::dvec3 lo(boundsMin), hi(boundsMax);

  ShadowPlan plan;
  for (const gpu_shared::LightData& light : lights) {
    gpu_shared::LightShadow shadow{};
    shadow.firstLayer = uint32_t(plan.layers.size());
    shadow.filterRadius = settings.filterRadius;
    shadow.normalOffsetTexels = settings.normalOffsetTexels;
    const int type = int(light.positionType.w);
    const glm::dvec3 position(glm::vec3(light.positionType));
    const glm::dvec3 direction = glm::normalize(glm::dvec3(glm::vec3(light.directionRange)));
    const double resolution = double(settings.resolution);

    if (type == SPEC_LIGHT_DIRECTIONAL) {
      float texelSize = 0.0f;
      plan.layers.push_back(orthographicFit(direction, lo, hi, settings, texelSize));
      shadow.layerCount = 1;
      shadow.perspective = 0;
      shadow.texelSize = texelSize;
    } else if (type == SPEC_LIGHT_SPOT && std::acos(std::clamp(light.cone.x, -1.0f, 1.0f)) <= kWideSpotRadians) {
      const double tanHalf = widened(std::tan(std::acos(double(light.cone.x))), settings);
      plan.layers.push_back(perspectiveLayer(position, direction, upFor(direction), tanHalf,
                                             depthRange(position, lo, hi)));
      shadow.layerCount = 1;
      shadow.perspective = 1;
      shadow.texelSize = float(2.0 * tanHalf / resolution);
    } else {
      // Point light (or a spot too wide for one frustum): the six cube faces.
      static const glm::dvec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                            {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      static const glm::dvec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                       {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
      const double tanHalf = widened(1.0, settings);
      const glm::dvec2 range = depthRange(position, lo, hi);
      for (int face = 0; face < 6; ++face)
        plan.layers.push_back(perspectiveLayer(position, forward[face], up[face], tanHalf, range));
      shadow.layerCount = 6;
      shadow.perspective = 1;
      shadow.texelSize = float(2.0 * tanHalf / resolution);
    }
    plan.lights.push_back(shadow);
  }
  return plan;
}

bool boxMayReachLayer(const glm::mat4& worldToClip, glm::vec3 lo, glm::vec3 hi) {
  // Relative to |w|: far above the float rounding of the GPU's own transform.
  constexpr float kMargin = 1.0e-4f;
  std::array<bool, 6> allOutside{true, true, true, true, true, true};
  for (const glm::vec3& corner : corners(lo, hi)) {
    const glm::vec4 c = worldToClip * glm::vec4(corner, 1.0f);
    const float slack = kMargin * (std::abs(c.w) + 1.0f);
    allOutside[0] = allOutside[0] && c.x < -c.w - slack;
    allOutside[1] = allOutside[1] && c.x > c.w + slack;
    allOutside[2] = allOutside[2] && c.y < -c.w - slack;
    allOutside[3] = allOutside[3] && c.y > c.w + slack;
    allOutside[4] = allOutside[4] && c.z < -slack;
    allOutside[5] = allOutside[5] && c.z > c.w + slack;
  }
  return std::none_of(allOutside.begin(), allOutside.end(), [](bool outside) { return outside; });
}

}  // namespace spec::render

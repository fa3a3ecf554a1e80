#include "engine/lighting/shadow_frusta.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/base/error.h"

namespace spec::lighting {

namespace {

std::array<glm::vec3, 8> corners(glm::vec3 lo, glm::vec3 hi) {
  return {glm::vec3(lo.x, lo.y, lo.z), glm::vec3(hi.x, lo.y, lo.z), glm::vec3(lo.x, hi.y, lo.z),
          glm::vec3(hi.x, hi.y, lo.z), glm::vec3(lo.x, lo.y, hi.z), glm::vec3(hi.x, lo.y, hi.z),
          glm::vec3(lo.x, hi.y, hi.z), glm::vec3(hi.x, hi.y, hi.z)};
}

// An up vector not parallel to `forward`.
glm::vec3 upFor(glm::vec3 forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

// Texels of margin each side so that the 2r x 2r bilinear taps around a point
// inside the frustum read texels that were drawn.
float marginTexels(const ShadowSettings& settings) { return float(settings.filterRadius) + 2.0f; }

// The layer over box [lo, hi] seen from `direction`, its depth range over
// [depthLo, depthHi] (which holds the box).
glm::mat4 orthographicFit(glm::vec3 direction, glm::vec3 lo, glm::vec3 hi, glm::vec3 depthLo, glm::vec3 depthHi,
                          const ShadowSettings& settings, float& texelSize) {
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(depthHi - depthLo), 1.0e-3f);
  const glm::mat4 view = glm::lookAtRH(centre - direction * (2.0f * radius), centre, upFor(direction));
  glm::vec3 vlo(1.0e30f), vhi(-1.0e30f);
  for (const glm::vec3& corner : corners(lo, hi)) {
    const glm::vec3 p = glm::vec3(view * glm::vec4(corner, 1.0f));
    vlo = glm::min(vlo, p);
    vhi = glm::max(vhi, p);
  }
  float zlo = 1.0e30f, zhi = -1.0e30f;
  for (const glm::vec3& corner : corners(depthLo, depthHi)) {
    const float z = (view * glm::vec4(corner, 1.0f)).z;
    zlo = std::min(zlo, z);
    zhi = std::max(zhi, z);
  }
  // Square texels over the larger side, grown by the filter margin.
  const float halfSide = 0.5f * std::max({vhi.x - vlo.x, vhi.y - vlo.y, 2.0e-3f});
  const float grown = halfSide * float(settings.resolution) /
                      (float(settings.resolution) - 2.0f * marginTexels(settings));
  const glm::vec2 mid = 0.5f * (glm::vec2(vlo) + glm::vec2(vhi));
  texelSize = 2.0f * grown / float(settings.resolution);
  const float depthMargin = 0.01f * radius;
  // View space looks down -Z: near is -max z, far is -min z.
  const glm::mat4 projection = glm::orthoRH_ZO(mid.x - grown, mid.x + grown, mid.y - grown,
                                               mid.y + grown, -zhi - depthMargin, -zlo + depthMargin);
  return projection * view;
}

// The focus inside the bounds, or none when it adds nothing: empty there, or
// at least half the bounds' size on every axis (a layer over it would be
// hardly finer than the whole scene's).
std::optional<ShadowFocus> clippedFocus(const std::optional<ShadowFocus>& focus, glm::vec3 lo, glm::vec3 hi) {
  if (!focus) return std::nullopt;
  const ShadowFocus clipped{glm::max(focus->lo, lo), glm::min(focus->hi, hi)};
  const glm::vec3 size = clipped.hi - clipped.lo;
  if (!(size.x > 0.0f && size.y > 0.0f && size.z > 0.0f)) return std::nullopt;
  if (glm::all(glm::greaterThanEqual(size, 0.5f * (hi - lo)))) return std::nullopt;
  return clipped;
}

// Near and far planes for a perspective layer at `eye` that must hold the bounds.
glm::vec2 depthRange(glm::vec3 eye, glm::vec3 lo, glm::vec3 hi) {
  float farthest = 0.0f;
  for (const glm::vec3& corner : corners(lo, hi)) farthest = std::max(farthest, glm::length(corner - eye));
  const float farPlane = std::max(farthest * 1.01f, 1.0e-2f);
  const float toBox = glm::length(glm::clamp(eye, lo, hi) - eye);
  const float nearPlane = std::max(0.9f * toBox, 1.0e-3f * farPlane);
  return {nearPlane, farPlane};
}

glm::mat4 perspectiveLayer(glm::vec3 eye, glm::vec3 forward, glm::vec3 up, float tanHalf,
                           glm::vec2 range) {
  const glm::mat4 view = glm::lookAtRH(eye, eye + forward, up);
  const glm::mat4 projection = glm::perspectiveRH_ZO(2.0f * std::atan(tanHalf), 1.0f, range.x, range.y);
  return projection * view;
}

// tan(half angle) grown so the filter margin lies outside `tanHalf`.
float widened(float tanHalf, const ShadowSettings& settings) {
  const float resolution = float(settings.resolution);
  return tanHalf * resolution / (resolution - 2.0f * marginTexels(settings));
}

bool isFinite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

}  // namespace

void checkRenderableBounds(glm::vec3 boundsMin, glm::vec3 boundsMax) {
  // In double: the bounds' size may overflow float.
  const glm::dvec3 lo(boundsMin), hi(boundsMax);
  const glm::dvec3 magnitude = glm::max(glm::abs(lo), glm::abs(hi));
  const double farthest = std::max({magnitude.x, magnitude.y, magnitude.z});
  if (!(farthest <= double(kMaxRenderCoordinate)))
    fail("scene bounds", "coordinates up to " + scientific(farthest) + " exceed what float32 can render (|x| <= " +
                             scientific(kMaxRenderCoordinate) + ")");
  const double size = glm::length(hi - lo);
  const double spacing = farthest * double(std::numeric_limits<float>::epsilon());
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
  if (settings.focus && !(isFinite(settings.focus->lo) && isFinite(settings.focus->hi) &&
                          glm::all(glm::lessThanEqual(settings.focus->lo, settings.focus->hi))))
    fail("shadow settings", "focus box is not finite and ordered");
  const std::optional<ShadowFocus> focus = clippedFocus(settings.focus, boundsMin, boundsMax);

  ShadowPlan plan;
  for (const gpu_shared::LightData& light : lights) {
    gpu_shared::LightShadow shadow{};
    shadow.firstLayer = uint32_t(plan.layers.size());
    shadow.filterRadius = settings.filterRadius;
    shadow.normalOffsetTexels = settings.normalOffsetTexels;
    const int type = int(light.positionType.w);
    const glm::vec3 position(light.positionType);
    const glm::vec3 direction = glm::normalize(glm::vec3(light.directionRange));
    const float resolution = float(settings.resolution);

    if (type == SPEC_LIGHT_DIRECTIONAL) {
      // The first layer's texel is the light's (shadow_lookup.glsl scales it
      // for the next by their matrices).
      float texelSize = 0.0f, wholeTexelSize = 0.0f;
      if (focus)
        plan.layers.push_back(orthographicFit(direction, focus->lo, focus->hi, boundsMin, boundsMax, settings, texelSize));
      plan.layers.push_back(
          orthographicFit(direction, boundsMin, boundsMax, boundsMin, boundsMax, settings, wholeTexelSize));
      shadow.layerCount = focus ? 2 : 1;
      shadow.perspective = 0;
      shadow.texelSize = focus ? texelSize : wholeTexelSize;
    } else if (type == SPEC_LIGHT_SPOT && std::acos(std::clamp(light.cone.x, -1.0f, 1.0f)) <= kWideSpotRadians) {
      const float tanHalf = widened(std::tan(std::acos(light.cone.x)), settings);
      plan.layers.push_back(perspectiveLayer(position, direction, upFor(direction), tanHalf,
                                             depthRange(position, boundsMin, boundsMax)));
      shadow.layerCount = 1;
      shadow.perspective = 1;
      shadow.texelSize = 2.0f * tanHalf / resolution;
    } else {
      // Point light (or a spot too wide for one frustum): the six cube faces.
      static const glm::vec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                           {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      static const glm::vec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                      {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
      const float tanHalf = widened(1.0f, settings);
      const glm::vec2 range = depthRange(position, boundsMin, boundsMax);
      for (int face = 0; face < 6; ++face)
        plan.layers.push_back(perspectiveLayer(position, forward[face], up[face], tanHalf, range));
      shadow.layerCount = 6;
      shadow.perspective = 1;
      shadow.texelSize = 2.0f * tanHalf / resolution;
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

}  // namespace spec::lighting

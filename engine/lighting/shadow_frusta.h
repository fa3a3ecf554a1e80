#pragma once
// Where each light's shadow map looks: one view-projection per layer of the
// shadow-map array, fitted to the scene's world bounds. CPU only: engine/render's
// shadow pass and the reflection module's own (reflection/api) plan with it.
// - Directional: one orthographic layer whose box holds the whole scene; with
//   a focus (ShadowSettings::focus), first a finer one over the focus.
// - Spot with outer cone <= kWideSpotRadians: one perspective layer over the
//   cone (widened by the PCF footprint).
// - Point, and wider spots: six 90-degree perspective layers, the faces of a
//   cube around the light (+X,-X,+Y,-Y,+Z,-Z), each widened by the PCF
//   footprint so taps near a face edge stay on that face.
// Shadow matrices map to Vulkan clip space with depth 0..1 and need no Y flip:
// the shader turns NDC xy into texture coordinates with ndc * 0.5 + 0.5, the
// same mapping the rasterizer used when it drew the layer.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "shared/render_types.h"
#include "shared/shading.h"

namespace spec::lighting {

inline constexpr float kWideSpotRadians = 1.0471976f;  // 60 degrees

// A world box that needs finer shadows than one layer over the whole scene
// gives: a curved mirror magnifies its surroundings (a teapot's base shows the
// table beside it many times larger than the table is drawn). A directional
// light gets a second orthographic layer, first, over the focus's width seen
// from the light and the whole scene's depth (so casters outside the box still
// shadow it); a lookup uses the first layer that holds it (shadow_lookup.glsl).
struct ShadowFocus {
  glm::vec3 lo{0.0f};
  glm::vec3 hi{0.0f};
};

struct ShadowSettings {
  uint32_t resolution = 1024;     // texels per side of every layer
  std::optional<ShadowFocus> focus;  // none: one layer per directional light
  uint32_t filterRadius = 1;      // 2r x 2r bilinear compare taps; 1: 3x3 texels, 4 taps
  float depthBiasConstant = 2.0f;  // Vulkan depthBiasConstantFactor
  float depthBiasSlope = 1.5f;     // depthBiasSlopeFactor
  float normalOffsetTexels = 1.0f;
};

struct ShadowPlan {
  std::vector<gpu_shared::LightShadow> lights;  // one per light
  std::vector<glm::mat4> layers;                // world to shadow clip space, per layer
};

// What float32 world coordinates can render (the GPU transforms them in
// float): no coordinate beyond kMaxRenderCoordinate (past about 1.8e19 squared
// lengths overflow and the frusta become infinite), and a float spacing at the
// scene's farthest coordinate (|x| * FLT_EPSILON) no coarser than
// 1/kMinRenderFeatures of the scene's size (its bounds' diagonal). Beyond that,
// vertices and shadow depths snap to a grid as coarse as a shadow texel:
// measured on a scene 8.6 units across with 1024^2 shadow maps, moved away
// from the origin, the image matched the original at 1e5 (spacing 1/720 of
// the size), showed shadow acne from 1.5e5 (1/480) and was black at 1e7.
inline constexpr float kMaxRenderCoordinate = 1.0e18f;
inline constexpr double kMinRenderFeatures = 512.0;

// Throws spec::Error ("scene bounds: ...", naming the coordinate and the
// bound) for bounds beyond what float32 can render.
void checkRenderableBounds(glm::vec3 boundsMin, glm::vec3 boundsMax);

// Throws spec::Error for a zero resolution or a filter radius over 4, and for
// bounds that checkRenderableBounds refuses, and for a focus that is not
// finite and ordered. The focus is clipped to the bounds; one empty there, or
// at least half their size on every axis, adds no layer.
ShadowPlan planShadows(const std::vector<gpu_shared::LightData>& lights, glm::vec3 boundsMin,
                       glm::vec3 boundsMax, const ShadowSettings& settings);

// False only when nothing inside the world box [lo, hi] can be drawn into the
// layer with clip matrix `worldToClip` (no depth clamp): all eight corners lie
// outside one of the clip planes -w <= x, y <= w, 0 <= z <= w. Each plane is
// linear in the world point, so this holds behind the eye (w < 0) as well. A
// box that touches a plane to within rounding is kept.
bool boxMayReachLayer(const glm::mat4& worldToClip, glm::vec3 lo, glm::vec3 hi);

}  // namespace spec::lighting

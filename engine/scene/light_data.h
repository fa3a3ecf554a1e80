#pragma once
// The one conversion from a scene light to the shader's LightData, used by the
// rasterizer (uploaded as a std430 array) and by the Embree reference, so both
// light the scene identically. Header-only: link specular_shader_shared.
#include <cmath>

#include "engine/scene/scene.h"
#include "shared/shading.h"

namespace spec::scene {

inline gpu_shared::LightData toLightData(const Light& light) {
  int type = SPEC_LIGHT_POINT;
  if (light.type == LightType::Directional) type = SPEC_LIGHT_DIRECTIONAL;
  if (light.type == LightType::Spot) type = SPEC_LIGHT_SPOT;
  gpu_shared::LightData data;
  data.positionType = glm::vec4(light.position, float(type));
  data.directionRange = glm::vec4(glm::normalize(light.direction), light.range);
  data.colorIntensity = glm::vec4(light.color, light.intensity);
  data.cone = glm::vec4(std::cos(light.outerConeAngle), std::cos(light.innerConeAngle), 0.0f, 0.0f);
  return data;
}

}  // namespace spec::scene

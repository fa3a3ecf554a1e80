#ifndef SPECULAR_SHARED_SHADING_H
#define SPECULAR_SHARED_SHADING_H
// The one description of lights and the BRDF, included by the GLSL shaders and
// by the C++ reference renderer so the two cannot drift apart.
//
// BRDF: glTF metallic-roughness. Lambert diffuse (1 - metallic) * base / pi plus
// a GGX specular lobe with Smith height-correlated visibility and Schlick
// Fresnel, F0 = mix(0.04, base, metallic). Roughness is perceptual; alpha =
// roughness^2, clamped away from 0 so a mirror still has a finite lobe.
//
// Lights: KHR_lights_punctual. Irradiance falls off as 1/d^2 with glTF's
// smooth range window; spots use the smoothstep-like cone attenuation from the
// extension's reference.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

#define SPEC_LIGHT_POINT 0
#define SPEC_LIGHT_DIRECTIONAL 1
#define SPEC_LIGHT_SPOT 2
#define SPEC_PI 3.14159265358979f

// std430 / C++ identical layout: four vec4.
struct LightData {
  vec4 positionType;     // xyz position (world), w: SPEC_LIGHT_*
  vec4 directionRange;   // xyz unit direction the light travels, w: range (0 = infinite)
  vec4 colorIntensity;   // rgb linear colour, w: intensity (cd or lux)
  vec4 cone;             // x: cos(outer), y: cos(inner), zw: unused
};

// Unit vector from the surface point towards the light.
SPEC_FN vec3 lightDirection(LightData light, vec3 position) {
  if (int(light.positionType.w) == SPEC_LIGHT_DIRECTIONAL) return -vec3(light.directionRange);
  return normalize(vec3(light.positionType) - position);
}

// Distance to the light (a large value for a directional light), for shadow rays.
SPEC_FN float lightDistance(LightData light, vec3 position) {
  if (int(light.positionType.w) == SPEC_LIGHT_DIRECTIONAL) return 1.0e30f;
  return length(vec3(light.positionType) - position);
}

// Irradiance on a surface facing the light (before the cosine), in W/m^2 per channel.
SPEC_FN vec3 lightIrradiance(LightData light, vec3 position) {
  vec3 radiantIntensity = vec3(light.colorIntensity) * light.colorIntensity.w;
  int type = int(light.positionType.w);
  if (type == SPEC_LIGHT_DIRECTIONAL) return radiantIntensity;
  vec3 toLight = vec3(light.positionType) - position;
  float distanceSquared = max(dot(toLight, toLight), 1.0e-8f);
  float attenuation = 1.0f / distanceSquared;
  float range = light.directionRange.w;
  if (range > 0.0f) {
    float ratio = distanceSquared / (range * range);
    float window = clamp(1.0f - ratio * ratio, 0.0f, 1.0f);
    attenuation *= window;
  }
  if (type == SPEC_LIGHT_SPOT) {
    float cosAngle = dot(vec3(light.directionRange), -normalize(toLight));
    float t = clamp((cosAngle - light.cone.x) / max(light.cone.y - light.cone.x, 1.0e-4f), 0.0f, 1.0f);
    attenuation *= t * t;
  }
  return radiantIntensity * attenuation;
}

// The BRDF times the cosine at the surface: f(l, v) * max(n.l, 0).
SPEC_FN vec3 brdfCosine(vec3 n, vec3 l, vec3 v, vec3 baseColor, float metallic, float roughness) {
  float nl = dot(n, l);
  float nv = dot(n, v);
  if (nl <= 0.0f || nv <= 0.0f) return vec3(0.0f);
  vec3 h = normalize(l + v);
  float nh = max(dot(n, h), 0.0f);
  float vh = max(dot(v, h), 0.0f);
  float alpha = max(roughness * roughness, 2.0e-3f);
  float a2 = alpha * alpha;
  float d = nh * nh * (a2 - 1.0f) + 1.0f;
  float distribution = a2 / (SPEC_PI * d * d);
  float lambdaV = nl * sqrt(nv * nv * (1.0f - a2) + a2);
  float lambdaL = nv * sqrt(nl * nl * (1.0f - a2) + a2);
  float visibility = 0.5f / max(lambdaV + lambdaL, 1.0e-8f);
  vec3 f0 = mix(vec3(0.04f), baseColor, metallic);
  float fresnelWeight = pow(1.0f - vh, 5.0f);
  vec3 fresnel = f0 + (vec3(1.0f) - f0) * fresnelWeight;
  vec3 diffuse = (1.0f - metallic) * baseColor / SPEC_PI;
  return (diffuse + fresnel * (distribution * visibility)) * nl;
}

// The reflectance of a reflector's mirror reflection, one formula for the
// real-time reflection passes and the Embree reference: Schlick's Fresnel with
// F0 = mix(0.04, base, metallic) at cosTheta = dot(n, v), n the reflector's
// exact surface normal and v the unit vector towards the viewer. A reflector's
// pixel is
//   emissive + sum over lights of shadeLight(..., roughness)  (its own direct
//                                           shading at its roughness: highlights)
//   + mirrorReflectance(base, metallic, dot(n, v)) * L(p, reflect(-v, n))
// where L is the radiance the reflected ray sees, shaded like any surface
// (background 0). After the last bounce (one in the real-time method) a
// reflector seen in a reflection gets its own direct shading only.
SPEC_FN vec3 mirrorReflectance(vec3 baseColor, float metallic, float cosTheta) {
  vec3 f0 = mix(vec3(0.04f), baseColor, metallic);
  float fresnelWeight = pow(1.0f - clamp(cosTheta, 0.0f, 1.0f), 5.0f);
  return f0 + (vec3(1.0f) - f0) * fresnelWeight;
}

// Outgoing radiance towards v from one light, without shadowing.
SPEC_FN vec3 shadeLight(LightData light, vec3 position, vec3 n, vec3 v, vec3 baseColor, float metallic,
                        float roughness) {
  vec3 l = lightDirection(light, position);
  return lightIrradiance(light, position) * brdfCosine(n, l, v, baseColor, metallic, roughness);
}

SPEC_SHARED_END

#endif

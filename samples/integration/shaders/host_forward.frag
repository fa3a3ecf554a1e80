#version 460
#extension GL_GOOGLE_include_directive : require
// The host's shading: glTF 2.0's metallic-roughness BRDF (the specification's
// appendix B: Lambert plus GGX, Smith height-correlated visibility, Schlick
// Fresnel) under KHR_lights_punctual point and directional lights, shadowed by
// the host's shadow map (one bilinear compare tap, the receiver moved one texel
// along its normal); no ambient. alpha = roughness^2 is kept above 2e-3 so a
// mirror's highlight stays finite.
#include "host_frame.glsl"

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 0) out vec4 outColor;
layout(set = 0, binding = 1) uniform sampler2DArrayShadow shadowMap;

const float PI = 3.14159265358979;

vec3 brdfCosine(vec3 n, vec3 l, vec3 v, vec3 base, float metallic, float roughness) {
  float nl = dot(n, l), nv = dot(n, v);
  if (nl <= 0.0 || nv <= 0.0) return vec3(0.0);
  vec3 h = normalize(l + v);
  float alpha = max(roughness * roughness, 2.0e-3);
  float a2 = alpha * alpha;
  float nh = max(dot(n, h), 0.0);
  float d = nh * nh * (a2 - 1.0) + 1.0;
  float ggx = a2 / (PI * d * d);
  float visibility =
      0.5 / max(nl * sqrt(nv * nv * (1.0 - a2) + a2) + nv * sqrt(nl * nl * (1.0 - a2) + a2), 1e-8);
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
  return ((1.0 - metallic) * base / PI + fresnel * ggx * visibility) * nl;
}

float visibility(HostLight light, vec3 n) {
  if (light.shadow.z == 0.0) return 1.0;
  vec4 clip = light.shadowMatrix * vec4(inWorld + n * light.shadow.y, 1.0);
  vec3 ndc = clip.xyz / clip.w;
  if (any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z > 1.0) return 1.0;
  return texture(shadowMap, vec4(ndc.xy * 0.5 + 0.5, light.shadow.x, ndc.z));
}

void main() {
  vec3 n = normalize(inNormal);
  vec3 v = normalize(eye.xyz - inWorld);
  vec3 radiance = vec3(0.0);
  for (uint i = 0; i < lightCount.x; ++i) {
    HostLight light = lights[i];
    vec3 l = -light.directionRange.xyz;
    vec3 irradiance = light.colorIntensity.rgb * light.colorIntensity.w;
    if (light.positionKind.w == 0.0) {
      vec3 toLight = light.positionKind.xyz - inWorld;
      float d2 = max(dot(toLight, toLight), 1e-8);
      l = toLight * inversesqrt(d2);
      float window = 1.0;
      if (light.directionRange.w > 0.0) {
        float ratio = d2 / (light.directionRange.w * light.directionRange.w);
        window = clamp(1.0 - ratio * ratio, 0.0, 1.0);
      }
      irradiance *= window / d2;
    }
    radiance += visibility(light, n) * irradiance * brdfCosine(n, l, v, baseColor.rgb, metallicRoughness.x,
                                        metallicRoughness.y);
  }
  outColor = vec4(radiance, 1.0);
}

// The filtered shadow-map lookup of engine/render's shadow maps, shared by
// every shader that shades a point with them (forward_lit.frag, and any host
// pass that must shadow exactly as the forward pass does). GLSL only; the
// includer declares, before including it, the bindings it reads:
//   LightData lights[]; LightShadow shadows[]; mat4 shadowMatrices[];
//   sampler2DArrayShadow shadowMap;
// (shared/shading.h and shared/render_types.h give the types.)
#ifndef SPECULAR_SHADOW_LOOKUP_GLSL
#define SPECULAR_SHADOW_LOOKUP_GLSL

// Index of the cube face whose frustum holds direction d (+X,-X,+Y,-Y,+Z,-Z).
uint shadowCubeFace(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0u : 1u;
  if (a.y >= a.z) return d.y >= 0.0 ? 2u : 3u;
  return d.z >= 0.0 ? 4u : 5u;
}

// Fraction of the light that reaches `position` (normal n, towards the
// light): a grid of bilinear hardware-compare taps one texel apart, 2r x 2r
// taps (r = filterRadius; r = 0: one tap), centred on the point, so r = 1
// filters over 3x3 texels with tent weights from 4 fetches.
// Acne is kept away twice: the shadow map is drawn with a slope-scaled depth
// bias, and the receiver is looked up from a point moved along its normal by
// a fraction of a shadow texel.
float shadowVisibility(uint lightIndex, vec3 position, vec3 n) {
  LightShadow shadow = shadows[lightIndex];
  if (shadow.layerCount == 0u) return 1.0;
  vec3 toPoint = position - lights[lightIndex].positionType.xyz;
  float texel = shadow.texelSize;
  if (shadow.perspective != 0u) texel *= length(toPoint);
  vec3 lookup = position + n * (texel * shadow.normalOffsetTexels);
  uint layer = shadow.firstLayer;
  if (shadow.layerCount == 6u) layer += shadowCubeFace(lookup - lights[lightIndex].positionType.xyz);
  vec2 texelUv = 1.0 / vec2(textureSize(shadowMap, 0).xy);
  if (shadow.perspective == 0u && shadow.layerCount > 1u && shadow.layerCount != 6u) {
    // Nested orthographic layers, finest first (a focus, then the whole
    // scene): the first whose drawn area holds every tap. A layer's texel is
    // the first's scaled by the ratio of their matrices' x scales.
    mat4 first = shadowMatrices[layer];
    float firstScale = length(vec3(first[0][0], first[1][0], first[2][0]));
    vec2 inner = 1.0 - 2.0 * (float(shadow.filterRadius) + 1.0) * texelUv;
    for (uint k = 0u; k < shadow.layerCount; ++k) {
      mat4 m = shadowMatrices[shadow.firstLayer + k];
      float layerTexel = shadow.texelSize * firstScale / length(vec3(m[0][0], m[1][0], m[2][0]));
      vec3 p = position + n * (layerTexel * shadow.normalOffsetTexels);
      vec4 c = m * vec4(p, 1.0);
      if (k + 1u == shadow.layerCount || all(lessThanEqual(abs(c.xy), inner * c.w))) {
        layer = shadow.firstLayer + k;
        lookup = p;
        break;
      }
    }
  }
  vec4 clip = shadowMatrices[layer] * vec4(lookup, 1.0);
  if (clip.w <= 0.0) return 1.0;
  vec3 ndc = clip.xyz / clip.w;
  // Outside the light's frustum nothing was drawn that could shadow it.
  if (any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z > 1.0) return 1.0;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  int taps = max(2 * int(shadow.filterRadius), 1);
  float centre = 0.5 * float(taps - 1);
  float lit = 0.0;
  for (int y = 0; y < taps; ++y) {
    for (int x = 0; x < taps; ++x) {
      vec2 offset = (vec2(x, y) - centre) * texelUv;
      lit += texture(shadowMap, vec4(uv + offset, float(layer), ndc.z));
    }
  }
  return lit / float(taps * taps);
}

#endif

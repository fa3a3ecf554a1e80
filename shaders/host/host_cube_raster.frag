#version 460
#extension GL_GOOGLE_include_directive : require
// One texel of a mesh reflector's cube map: (r, grad r) with
// grad r = -r (n - (n.d) d) / (n.d), d the texel-centre direction and n the
// vertex normal interpolated at the point the texel's ray meets (perspective-
// correct interpolation from O is the ray's barycentric weights), the facet's
// where it is unusable, as the CPU builder of
// reflection/solver/reflector_mesh_cube_map.cpp does. Texels no triangle
// covers keep the clear value r = 0 (the CPU check at creation refuses a mesh
// that does not enclose O). With writePatches the second target, the patch
// cube, gets the triangle's patch bit.
#include "host_cube_raster.glsl"

layout(location = 0) in vec3 fromOrigin;
layout(location = 1) in vec3 normal;
layout(location = 2) flat in uint trianglePatchBit;
layout(location = 0) out vec4 texel;
layout(location = 1) out uint patchBit;

void main() {
  vec2 st = 2.0 * gl_FragCoord.xy / push.faceSize - 1.0;
  vec3 d = normalize(kFaceRight[push.face] * st.x + kFaceDown[push.face] * st.y + kFaceForward[push.face]);
  float r = length(fromOrigin);
  // The facet's normal: fromOrigin is linear over the triangle's plane.
  vec3 facet = cross(dFdx(fromOrigin), dFdy(fromOrigin));
  vec3 n = normal;
  if (!(dot(n, d) > 1e-3 * length(n))) n = dot(facet, d) > 0.0 ? facet : -facet;
  n = normalize(n);
  float nd = max(dot(n, d), 1e-4);
  texel = vec4(r, -r * (n - dot(n, d) * d) / nd);
  patchBit = trianglePatchBit;
}

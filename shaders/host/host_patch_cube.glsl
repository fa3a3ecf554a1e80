// Lookups in a split reflector's patch cube (reflection/api/reflector_patches.h:
// per texel of its cube map, 1 << the patch of the surface there). The includer
// declares `patchCube`, an r32ui uimage2DArray of the cube's six faces.
#ifndef SPECULAR_HOST_PATCH_CUBE_GLSL
#define SPECULAR_HOST_PATCH_CUBE_GLSL

// The face and texel of direction d, as the cube build's faceDirection.
ivec3 patchCubeTexel(vec3 d) {
  vec3 a = abs(d);
  uint face;
  float sc, tc, major;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0.0 ? 0u : 1u;
    major = a.x;
    sc = d.x > 0.0 ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y > 0.0 ? 2u : 3u;
    major = a.y;
    sc = d.x;
    tc = d.y > 0.0 ? d.z : -d.z;
  } else {
    face = d.z > 0.0 ? 4u : 5u;
    major = a.z;
    sc = d.z > 0.0 ? d.x : -d.x;
    tc = -d.y;
  }
  int faceSize = imageSize(patchCube).x;
  vec2 st = (vec2(sc, tc) / major + 1.0) * 0.5 * float(faceSize);
  return ivec3(clamp(ivec2(st), ivec2(0), ivec2(faceSize - 1)), int(face));
}

// The patches at direction d about O, within `reach` texels (in the same face).
uint patchesNear(vec3 d, int reach) {
  ivec3 t = patchCubeTexel(d);
  uint bits = 0u;
  int last = imageSize(patchCube).x - 1;
  for (int y = -reach; y <= reach; ++y)
    for (int x = -reach; x <= reach; ++x)
      bits |= imageLoad(patchCube, ivec3(clamp(t.xy + ivec2(x, y), ivec2(0), ivec2(last)), t.z)).r;
  return bits;
}

#endif

// The cube faces of a mesh reflector's r(d) map as camera frames at O, for
// host_cube_raster.{vert,frag}: the texel direction of face f at face
// coordinates (sc, tc) in [-1, 1] is right * sc + down * tc + forward, with
// the layer order and orientation of cubeFaceDirection
// (reflection/solver/reflector_cube_map.h), so a point q relative to O lies
// at sc = dot(right, q) / dot(forward, q) and tc likewise. GLSL only.
#ifndef SPECULAR_HOST_CUBE_RASTER_GLSL
#define SPECULAR_HOST_CUBE_RASTER_GLSL

layout(push_constant) uniform Push {
  vec3 origin;     // O, the mesh's own space
  uint face;       // the layer drawn, 0..5: +X, -X, +Y, -Y, +Z, -Z
  float nearPlane; // closer to O than any of the mesh, along the face's axis
  float faceSize;  // texels per edge
  uint writePatches;  // 1: a split reflector's patch cube is drawn too (reflector_patches.h)
} push;

const vec3 kFaceRight[6] = vec3[](vec3(0, 0, -1), vec3(0, 0, 1), vec3(1, 0, 0), vec3(1, 0, 0),
                                  vec3(1, 0, 0), vec3(-1, 0, 0));
const vec3 kFaceDown[6] = vec3[](vec3(0, -1, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1),
                                 vec3(0, -1, 0), vec3(0, -1, 0));
const vec3 kFaceForward[6] = vec3[](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0),
                                    vec3(0, 0, 1), vec3(0, 0, -1));

#endif

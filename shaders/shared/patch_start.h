#ifndef SPECULAR_SHARED_PATCH_START_H
#define SPECULAR_SHARED_PATCH_START_H
// The start of a vertex's solve on a patch of a split reflector from the
// patch's candidates (shaders/host/host_patches.comp, reflection/api/
// patch_pass.h), shared with its C++ test: a candidate P (normal n, unit way
// to the eye toE) scores the cosine between n and the half vector of toE and
// the way to the vertex V; the best candidate starts the solve, and a vertex
// none scores SPEC_PATCH_SKIP_BELOW for is not solved on the patch.
#include "shared/compat.h"

SPEC_SHARED_BEGIN

// 25 degrees, more than the normals turn between neighbouring candidates on
// the teapot's patches.
#define SPEC_PATCH_SKIP_BELOW 0.906f

// The candidate's score for V, or -2 when V lies behind its tangent plane.
SPEC_FN float patchStartScore(vec3 p, vec3 n, vec3 toE, vec3 v) {
  vec3 toV = normalize(v - p);
  if (dot(n, toV) <= 0.0f) return -2.0f;
  return dot(normalize(toE + toV), n);
}

// The cosine and sine of 52 degrees: twice the 25.04 degrees whose cosine is
// SPEC_PATCH_SKIP_BELOW, and 2 degrees for rounding.
#define SPEC_PATCH_MIRROR_REACH_COS 0.61566148f
#define SPEC_PATCH_MIRROR_REACH_SIN 0.78801075f

// The direction toward which the candidate mirrors the way to the eye.
SPEC_FN vec3 patchMirror(vec3 n, vec3 toE) { return 2.0f * dot(n, toE) * n - toE; }

// False when no vertex in `ball` (xyz its centre, w its radius) can score
// SPEC_PATCH_SKIP_BELOW at the candidate (P, n, its patchMirror), so a
// search for the best candidate of a vertex there that reaches that score
// may leave it out. A score of cos(a) or more needs a half vector within a
// of n; V's way from P is toE mirrored about that half vector, and mirroring
// about two axes apart by a gives directions at most 2a apart (the two
// half-turns compose to a turn by 2a): the way to V lies within 2a of the
// mirror direction. The ball's ways from P lie within b = asin(w / |centre -
// P|) of its centre's, so the ball is out of reach where its centre's way
// is more than 2a + b from the mirror direction. One square root, no
// division: llvmpipe runs it for 8 candidates per vertex.
SPEC_FN bool patchCandidateMayStart(vec3 p, vec3 n, vec3 mirror, vec4 ball) {
  vec3 w = vec3(ball) - p;
  vec3 a = abs(w);
  // 1e-5 |w| or more for rounding in V - P (|w| <= sqrt(3) max |w_i|).
  float radius = ball.w + 1.8e-5f * max(a.x, max(a.y, a.z));
  float squared = dot(w, w);
  if (squared <= radius * radius) return true;  // the ball holds P
  if (dot(n, w) < -radius) return false;        // it lies behind the tangent plane
  // cos(angle(w, mirror)) >= cos(52 degrees + b), times |w| (cos b |w| =
  // sqrt(|w|^2 - w^2), sin b |w| = w); 52 degrees + b stays below 180.
  return dot(w, mirror) + SPEC_PATCH_MIRROR_REACH_SIN * radius >=
         SPEC_PATCH_MIRROR_REACH_COS * sqrt(squared - radius * radius);
}

SPEC_SHARED_END

#endif

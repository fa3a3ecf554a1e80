#pragma once
// SPECULAR_SKIP_PATCH_UNREACHABLE: which instances a later patch of a split
// reflector (reflector_patches.h) can show from an eye. A vertex V reflects at
// P only if the normal at P bisects the directions from P to the eye and to
// V. A patch is cut into pieces, each a ball holding its points and a cone
// holding its normals; from an eye E outside the ball, the directions from E
// to the ball lie within beta = asin(r / |c - E|) of its centre's, reflecting
// about a fixed normal is an isometry, and turning the normal by theta turns
// the reflected direction by at most 2 theta: the mirror directions lie
// within beta + 2 alpha of the centre's direction reflected about the cone's
// axis. An instance's ball that no piece's mirror directions reach (grown by
// both balls' radii seen from the piece) is not solved in the patch. All in
// the reflector's own space. Internal to reflection/api.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace spec::reflection::api {

struct PatchSplit;

// The pieces a patch is cut into for the test, at most this many.
constexpr uint32_t kPiecesPerPatch = 64;

struct PatchPiece {
  glm::vec3 center{0.0f};  // a ball holding the piece's points
  float radius = 0.0f;
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // a cone holding its normals
  float halfAngle = 3.14159265f;     // radians; pi: any normal
};

// Per patch of `split` but the first, up to kPiecesPerPatch pieces (object
// space) that hold what the solver can answer on the patch, not only the
// patch's own triangles: the patch filter keeps an answer within a texel of
// the patch in its cube map (faces of cubeFaceSize texels about `origin`) and
// the solver's normal there interpolates neighbouring texels, so each piece
// also holds every triangle whose directions from `origin` come within 4
// texels of the piece's. Normals: the mesh's area-weighted vertex normals and
// its facets', 3 degrees to spare (the mesh's own normals must lie that close
// to them). The first patch's entry is empty.
std::vector<std::vector<PatchPiece>> patchPieces(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                                                 uint32_t indexCount, const PatchSplit& split,
                                                 const glm::vec3& origin, uint32_t cubeFaceSize);

// False when no normal of the piece's cone can face `eye` from any point of
// its ball (n . (E - P) <= 0 throughout).
bool pieceMayFaceEye(const PatchPiece& piece, const glm::vec3& eye);

// False when no point of `ball` (centre, radius w; w <= 0: unknown) can be
// reflected to `eye` at a point of the piece's ball about a normal of its
// cone that faces the eye.
bool pieceMayReflect(const PatchPiece& piece, const glm::vec3& eye, const glm::vec4& ball);

}  // namespace spec::reflection::api

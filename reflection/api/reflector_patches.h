#pragma once
// Several reflections per vertex on a star-shaped mesh reflector that is not
// convex (SpecularContextDesc::severalReflections): the mesh is split at
// creation into patches, the connected regions of one curvature class:
// convex (or flat), or curving inwards along some direction (a teapot's body,
// its lid's dome, the lid's neck, the crease where the lid meets its ring).
// A vertex reflects at most once in each; the frame solves and draws each
// patch as its own internal reflector (patch_pass.h). Internal to
// reflection/api.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "reflection/api/api_state.h"
#include "reflection/api/patch_reach.h"

namespace spec::reflection::api {

// At most this many patches (the patch cube stores one bit per patch).
constexpr uint32_t kMaxPatches = 8;
// Start candidates kept per patch (spread over its triangles).
constexpr uint32_t kPatchCandidates = 64;

// The CPU split of a mesh (indices relative to its first vertex).
struct PatchSplit {
  uint32_t count = 1;                      // 1: one patch, nothing to split
  std::vector<uint32_t> patchOfTriangle;   // per triangle
  std::vector<uint32_t> firstTriangle;     // per patch, in the patch order
  std::vector<uint32_t> triangleCount;     // per patch
  std::vector<uint32_t> order;             // triangles sorted by patch
  // Per patch, the box of its vertices (object space): the pixels it can cover.
  std::vector<glm::vec3> lower, upper;
  // kPatchCandidates per patch: (P, patch) then (n, 0), object space.
  std::vector<glm::vec4> candidates;
  // Per patch, what SPECULAR_SKIP_PATCH_UNREACHABLE tests (patch_reach.h):
  // filled by patchPieces, empty for patch 0.
  std::vector<std::vector<PatchPiece>> pieces;
};

// Vertex v of `positions` (float3 each).
inline glm::vec3 vertexPosition(const float* positions, uint32_t v) {
  return {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
}

// Per vertex of `positions` (float3 each), the unit sum of its triangles'
// area-weighted normals (0 for a vertex of no triangle).
std::vector<glm::vec3> areaWeightedNormals(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                                           uint32_t indexCount);

// Classifies each triangle by the normal curvature along its edges, from
// area-weighted vertex normals of `positions` (float3 per vertex): a triangle
// with an edge whose normals converge by more than a curvature radius of 50
// times `size` is concave, else convex (or flat). The connected regions of
// one class with at least 8 triangles become the patches, the largest first
// (at most kMaxPatches); the rest joins patch 0.
PatchSplit splitIntoPatches(const float* positions, uint32_t vertexCount, const uint32_t* indices,
                            uint32_t indexCount, float size);

// The pixels of `within` that a patch's box (lower, upper) can cover, one
// pixel to spare on each side: its corners by `toPixels` (object space to
// framebuffer pixels times w, w > 0 in front of the eye); `within` itself
// when part of the box lies behind the eye; 0 x 0 when it covers none.
VkRect2D patchScreenRect(const glm::mat4& toPixels, const glm::vec3& lower, const glm::vec3& upper,
                         const VkRect2D& within);

// A split shape's GPU side.
struct ReflectorPatches {
  const SpecularMesh_T* source = nullptr;  // the mesh split
  uint32_t count = 1;
  std::vector<uint32_t> firstTriangle, triangleCount;
  std::vector<glm::vec3> lower, upper;  // PatchSplit's
  std::vector<std::vector<PatchPiece>> pieces;  // PatchSplit's
  // The mesh with its triangles in patch order (the host's streams, the
  // module's UINT32 index buffer): the mask of patch k draws its range.
  SpecularMesh_T sorted;
  gpu::Buffer indices;        // Upload: the sorted index list
  gpu::Buffer candidates;     // Upload: PatchSplit::candidates
  std::vector<glm::vec4> cpuCandidates;  // the same
  gpu::Buffer patchOfTriangle;  // Upload: read by the cube-map build
  // Per texel of the reflector's cube map, 1 << the patch of the surface
  // there (R32_UINT, written by the build, GENERAL for storage reads).
  gpu::Image cube;
  VkImageView layers = VK_NULL_HANDLE;  // its 2D-array view
};

// Creates the GPU side of `split` for `mesh` (its CPU indices relative to
// its first vertex).
std::shared_ptr<ReflectorPatches> createPatches(SpecularContext_T& context, const SpecularMesh_T& mesh,
                                                const uint32_t* indices, const PatchSplit& split);
void destroyPatches(VkDevice device, ReflectorPatches& patches);

}  // namespace spec::reflection::api

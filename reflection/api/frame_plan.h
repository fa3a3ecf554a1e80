#pragma once
// The CPU half of specularRecordFrame: the host's frame description checked
// and turned into what the recording needs (world-vertex numbering, the
// HostInstance array, solver parameters per reflector, descriptor sets).
// Building a plan records nothing, so a refused frame leaves the host's command
// buffer untouched. Internal to reflection/api.
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include "engine/gpu/vulkan_api.h"

#include "reflection/api/api_state.h"
#include "reflection/api/own_shadows.h"
#include "reflection/solver/solver_pass.h"
#include "shared/host_api.h"
#include "shared/solver_types.h"

namespace spec::reflection::api {

struct PlannedReflector {
  const SpecularReflector* host = nullptr;
  SpecularReflectorShape shape = nullptr;
  glm::mat4 localToWorld{1.0f};
  glm::mat4 worldToLocal{1.0f};
  float scale = 1.0f;
  bool cubeMap = false;  // solved in its own space (else in world space)
  bool onScreen = false;
  gpu_shared::SolverParams params{};
  // Per host instance: 1 when its vertices are solved and its triangles drawn
  // in this reflector (the skipping rules of SpecularSkipRule decide).
  std::vector<uint8_t> solves;
  // A sphere mirror seen from outside: world centre and radius (w 0 otherwise).
  glm::vec4 convexSphere{0.0f};
  // Temporal reuse (temporal_reuse.h): the slot's last solution is used as it
  // is (no transform or solve recorded), or positions are compared with it.
  bool reuseSolution = false;
  bool trackMotion = false;
  float depthScale = 1.0f;
  // The rectangle of the target that holds the reflector's pixels: its bounds
  // projected, within the extent (the whole extent with
  // SPECULAR_SKIP_OUTSIDE_REFLECTOR_RECT off; never empty). The render area
  // of its back-face, reflected-scene and composite passes; with
  // cullTriangles the compaction drops the reflected triangles that cover no
  // pixel centre of it.
  VkRect2D screenRect{};
  bool cullTriangles = false;
  // SPECULAR_SKIP_DISTANT_BY_ENVMAP (distant_envmap.h): per host instance, 1
  // when it is shown by the environment map instead of solved; the map's
  // face size and depth range, and whether this frame captures it again.
  std::vector<uint8_t> envMapped;
  bool anyEnvMapped = false;
  uint32_t envFaceSize = 0;
  glm::vec2 envDepthRange{0.0f};
  bool recapture = false;
  uint32_t drawEntry = 0;  // its HostInstance
  // A split shape (patch_pass.h): 1 + the patch this entry solves and draws,
  // and the range of the shape's sorted indices its mask draws; 0: whole.
  uint32_t patch = 0;
  uint32_t maskFirstIndex = 0;
  uint32_t maskIndexCount = 0;
  // A concave mirror's second image (second_images.h): the entry of its
  // first, in whose reflected-scene pass it is drawn; kNoFirstImage otherwise.
  static constexpr uint32_t kNoFirstImage = UINT32_MAX;
  uint32_t firstImage = kNoFirstImage;
  VkDescriptorSet computeSet = VK_NULL_HANDLE;
  VkDescriptorSet drawSet = VK_NULL_HANDLE;
  SolverBindings solverSet;
  VkDescriptorSet meshSet = VK_NULL_HANDLE;
  VkDescriptorSet textureSet = VK_NULL_HANDLE;

  // Its vertices are transformed and solved this frame (not off screen, not
  // a reused solution).
  bool solvesNow() const { return onScreen && !reuseSolution; }
  bool secondImage() const { return firstImage != kNoFirstImage; }
};

struct FramePlan {
  const SpecularFrameDesc* frame = nullptr;
  uint32_t slotIndex = 0;
  glm::mat4 viewProjection{1.0f};
  glm::vec3 eye{0.0f};
  float projection22 = 0.0f;
  float projection32 = 0.0f;
  uint32_t worldVertices = 0;
  uint32_t indices = 0;
  uint32_t edgeVertices = 0;  // extra vertex slots of the edge pass (0: edges off)
  std::vector<glm::mat4> objectToWorld;        // per host instance
  std::vector<uint32_t> firstVertex;           // per host instance, world-vertex numbering
  std::vector<gpu_shared::HostInstance> drawn;  // instances, then reflectors
  std::vector<VkDescriptorSet> instanceMeshSets;     // per host instance
  std::vector<VkDescriptorSet> instanceTextureSets;  // per host instance
  std::vector<PlannedReflector> reflectors;
  uint32_t lightCount = 0;
  std::optional<OwnShadowFrame> ownShadows;  // the module's own shadow maps this frame

  // World to framebuffer pixels (x / w, y / w), w > 0 in front of the eye.
  glm::mat4 worldToPixels() const;

  // One past host instance `instance`'s last world vertex.
  uint32_t vertexEnd(uint32_t instance) const {
    return instance + 1 < firstVertex.size() ? firstVertex[instance + 1] : worldVertices;
  }
};

// The world bounding sphere of an instance of `mesh` (SpecularMeshDesc's
// bounds; w 0 when it gives none).
glm::vec4 worldBounds(const SpecularMesh_T& mesh, const glm::mat4& objectToWorld);

// x0, y0, x1, y1 of `rect`, for the shaders' culling rectangles.
glm::vec4 rectCorners(const VkRect2D& rect);

// Throws ApiError (INVALID_ARGUMENT and the field) for a bad description.
FramePlan planFrame(SpecularContext_T& context, const SpecularFrameDesc& frame);

// Sizes the slot, writes its upload buffers and allocates its sets for `plan`.
void bindFrame(SpecularContext_T& context, FramePlan& plan);

}  // namespace spec::reflection::api

#pragma once
// The reflector as an RGBA32F cube map around O: per texel r(d) and grad r(d)
// (a tangent vector, world units per radian), so one texture read gives both.
// Layout and face selection follow Vulkan exactly (layers +X, -X, +Y, -Y, +Z,
// -Z; row 0 of a face at t = 0), so the CPU sampler here and the GPU's
// textureLod see the same texels.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"

namespace spec::reflection {

struct ReflectorModel;

struct ReflectorCubeMap {
  uint32_t faceSize = 0;
  glm::vec3 origin{0.0f};    // O, world space
  std::vector<float> texels;  // 6 * faceSize^2 * 4 floats, face-major then row-major

  glm::vec4 texel(uint32_t face, uint32_t x, uint32_t y) const {
    const size_t i = ((size_t(face) * faceSize + y) * faceSize + x) * 4;
    return {texels[i], texels[i + 1], texels[i + 2], texels[i + 3]};
  }
};

// The (unnormalised) direction through face coordinates (s, t) in [0, 1] of `face`.
glm::vec3 cubeFaceDirection(uint32_t face, float s, float t);

// Throws spec::Error for a face size outside 2..4096.
void checkCubeFaceSize(uint32_t faceSize);

// A cube map of `faceSize` around `origin` with every texel filled from
// evaluate(unit direction at the texel centre) -> (r, grad r): the one texel
// loop that every builder (analytic, revolution, mesh) shares.
template <typename Evaluate>
ReflectorCubeMap fillCubeMap(uint32_t faceSize, const glm::vec3& origin, Evaluate evaluate) {
  checkCubeFaceSize(faceSize);
  ReflectorCubeMap cube;
  cube.faceSize = faceSize;
  cube.origin = origin;
  cube.texels.resize(size_t(6) * faceSize * faceSize * 4);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < faceSize; ++y) {
      for (uint32_t x = 0; x < faceSize; ++x) {
        const glm::vec3 d = glm::normalize(
            cubeFaceDirection(face, (float(x) + 0.5f) / float(faceSize), (float(y) + 0.5f) / float(faceSize)));
        const glm::vec4 value = evaluate(d);
        const size_t i = ((size_t(face) * faceSize + y) * faceSize + x) * 4;
        for (int c = 0; c < 4; ++c) cube.texels[i + c] = value[c];
      }
    }
  }
  return cube;
}

// Bilinear sample at direction d (need not be unit), seamless across faces as
// Vulkan's cube sampling: a tap beyond a face edge reads the adjacent face.
glm::vec4 sampleCubeMap(const ReflectorCubeMap& cube, const glm::vec3& d);

// Samples an analytic model (Sphere or Ellipsoid evaluation) at every texel
// centre. Throws spec::Error for a face size outside 2..4096 or a cube-map model.
ReflectorCubeMap buildCubeMap(const ReflectorModel& analytic, uint32_t faceSize);

// A surface of revolution around `axis` through `origin`: r(d) = radius(cos angle
// between d and axis), with its derivative, e.g. a kettle-like body. Throws
// spec::Error for a bad face size or a non-positive radius anywhere.
struct RevolutionProfile {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  // r(c) = a0 + a1 c + a2 c^2 + a3 c^3 for c = cos(angle from the axis).
  glm::vec4 coefficients{1.0f, 0.0f, 0.0f, 0.0f};
};
ReflectorCubeMap buildCubeMap(const RevolutionProfile& profile, const glm::vec3& origin,
                              uint32_t faceSize);

// Casts one ray from `origin` through every texel centre against the instance's
// world-space triangles (Embree). Throws spec::Error naming the first direction
// whose ray meets the surface more than once (the mesh is not star-shaped
// around O) or misses it (O is not enclosed).
ReflectorCubeMap buildCubeMapFromMesh(const scene::Scene& scene, uint32_t instance,
                                      const glm::vec3& origin, uint32_t faceSize);

}  // namespace spec::reflection

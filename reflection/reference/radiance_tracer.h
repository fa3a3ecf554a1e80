#pragma once
// Radiance along one ray, with the shading of shaders/shared/shading.h: direct
// light from every light with exact hard shadows, emissive, and on reflectors
// the mirror reflection (mirrorReflectance times the reflected ray's radiance)
// while bounces remain. No ambient; rays that miss return 0.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/reference/embree_scene.h"
#include "shared/shading.h"

namespace spec::reference {

// Shadow and reflection rays start this far from the surface along its
// viewer-side geometric normal, so they do not hit their own surface again:
// 1e-4 scene units, relative to the point's largest coordinate beyond 1, or,
// when smaller, 1e-5 of the scene's size (its bounds' diagonal) plus 32 float
// steps (FLT_EPSILON, 1.2e-7, relative) of that coordinate, so that in a
// scene a few thousandths across the offset does not swallow its shadows;
// Embree's robust hit points are a few float steps off.
float surfaceOffset(const glm::vec3& position, float sceneSize);

class RadianceTracer {
 public:
  // All arguments must outlive the tracer; the scene must have passed
  // validateReferenceInput (materials and textures in range).
  RadianceTracer(const scene::Scene& scene, const EmbreeScene& embree,
                 std::vector<gpu_shared::LightData> lights, int bounces);

  // What a primary ray met first, besides its radiance.
  struct FirstHit {
    uint32_t instanceId = 0;      // instance index + 1, 0 on a miss
    uint32_t shadowedLights = 0;  // bit l: light l (l < 32) would light the point but is occluded
  };

  // Radiance arriving at `origin` from the first surface along unit `direction`
  // with t in [tNear, tFar] (a primary ray's near and far planes); `firstHit`,
  // when non-null, receives what that first surface was.
  glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar,
                     FirstHit* firstHit = nullptr) const;

 private:
  struct SurfaceMaterial {
    glm::vec3 baseColor;
    float metallic;
    float roughness;
    glm::vec3 emissive;
  };

  glm::vec3 trace(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar, int depth,
                  FirstHit* firstHit) const;
  SurfaceMaterial materialAt(const SurfaceHit& hit) const;
  glm::vec3 directLight(const SurfaceHit& hit, const glm::vec3& n, const glm::vec3& v,
                        const glm::vec3& shadowOrigin, const SurfaceMaterial& material,
                        uint32_t& shadowedLights) const;

  const scene::Scene& scene_;
  const EmbreeScene& embree_;
  std::vector<gpu_shared::LightData> lights_;
  int bounces_;
};

}  // namespace spec::reference

#pragma once
// The Embree scene of a spec::scene::Scene: every instance's triangles baked to
// world space (with world-space vertex normals and uvs kept for
// interpolation), except sphere and ellipsoid reflectors, which are analytic
// user geometries. Robust mode. Geometry id = instance index.
#include <cstdint>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "engine/scene/scene.h"
#include "reflection/reference/embree_device.h"
#include "reflection/shape/reflector_surface.h"

namespace spec::reference {

// The largest coordinate (and camera eye) the reference takes: Embree asserts
// that every ray origin lies within 1.844e18 of the world origin, and beyond
// about 1.8e19 squared lengths overflow float.
inline constexpr float kMaxReferenceCoordinate = 1.0e18f;

// A ray's closest hit, ready for shading.
struct SurfaceHit {
  float t = 0.0f;
  glm::vec3 position{0.0f};
  glm::vec3 geometricNormal{0.0f};  // unit; the front side (CCW winding, or outward)
  glm::vec3 shadingNormal{0.0f};    // unit; interpolated vertex normal, or the exact normal
  glm::vec2 uv{0.0f};               // (0, 0) on analytic surfaces
  uint32_t instance = 0;
};

class EmbreeScene {
 public:
  // Validates and bakes the scene. threads: Embree build threads (0: all).
  // Throws spec::Error for out-of-range indices, non-finite vertices or
  // transforms, geometry beyond kMaxReferenceCoordinate, and Embree errors.
  EmbreeScene(const scene::Scene& scene, int threads);
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Closest hit with t in [tNear, tFar]; thread-safe.
  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar,
                 SurfaceHit& hit) const;
  // Whether anything lies along the ray with t in [0, tFar]; thread-safe.
  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tFar) const;

  bool isReflector(uint32_t instance) const { return geometries_[instance].reflector; }

  // The diagonal of the world bounds of all geometry (0 for an empty scene).
  float size() const { return size_; }

  // Throws if Embree reported an error during tracing.
  void checkDevice() const { device_.check("tracing"); }

 private:
  // An instance's triangles in world space; empty for analytic surfaces.
  struct InstanceGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<uint32_t> indices;
    float windingSign = 1.0f;  // -1 when the transform mirrors (front faces turn clockwise)
    bool analytic = false;
    reflection::Ellipsoid ellipsoid;  // analytic surfaces
    bool reflector = false;
  };

  void bakeTriangles(const scene::Scene& scene, uint32_t instance);
  void attachTriangles(uint32_t instance);
  void fillTriangleHit(const RTCHit& rtcHit, SurfaceHit& hit) const;

  struct SceneRelease {
    void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
  };

  EmbreeDevice device_;  // declared first: outlives the scene
  std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
  std::vector<InstanceGeometry> geometries_;  // by instance index; never resized after attach
  float size_ = 0.0f;
};

}  // namespace spec::reference

#pragma once
// Single Embree 3 rays from glm vectors, for the reference renderer (the
// module's own CPU rays, in the mesh cube-map builder, use
// reflection/solver/triangle_bvh.h). Header-only; users link Embree themselves.
#include <embree3/rtcore.h>
#include <glm/glm.hpp>

namespace spec::reflection {

inline RTCRay makeEmbreeRay(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar) {
  RTCRay ray{};
  ray.org_x = origin.x;
  ray.org_y = origin.y;
  ray.org_z = origin.z;
  ray.dir_x = direction.x;
  ray.dir_y = direction.y;
  ray.dir_z = direction.z;
  ray.tnear = tNear;
  ray.tfar = tFar;
  ray.mask = 0xFFFFFFFFu;
  return ray;
}

// A ray with no hit yet (geomID and instID invalid), ready for rtcIntersect1.
inline RTCRayHit makeEmbreeRayHit(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar) {
  RTCRayHit query{};
  query.ray = makeEmbreeRay(origin, direction, tNear, tFar);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return query;
}

}  // namespace spec::reflection

#include "reflection/reference/analytic_geometry.h"

#include <cmath>
#include <limits>

namespace spec::reference {
namespace {

const reflection::Ellipsoid& ellipsoidOf(void* user) {
  return *static_cast<const reflection::Ellipsoid*>(user);
}

void bounds(const RTCBoundsFunctionArguments* args) {
  const reflection::Ellipsoid& e = ellipsoidOf(args->geometryUserPtr);
  // Half extent along world axis k: |row k of (axes * diag(radii))|, padded by a
  // relative 1e-5 so the box never clips the surface through rounding.
  glm::vec3 half;
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 row(e.axes[0][k] * e.radii[0], e.axes[1][k] * e.radii[1], e.axes[2][k] * e.radii[2]);
    half[k] = glm::length(row) * (1.0f + 1e-5f);
  }
  RTCBounds* box = args->bounds_o;
  box->lower_x = e.center.x - half.x;
  box->lower_y = e.center.y - half.y;
  box->lower_z = e.center.z - half.z;
  box->upper_x = e.center.x + half.x;
  box->upper_y = e.center.y + half.y;
  box->upper_z = e.center.z + half.z;
}

glm::vec3 origin(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}

glm::vec3 direction(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

void intersectN(const RTCIntersectFunctionNArguments* args) {
  const reflection::Ellipsoid& e = ellipsoidOf(args->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const glm::vec3 o = origin(ray, args->N, i);
    const glm::vec3 d = direction(ray, args->N, i);
    float t = 0.0f;
    const float tNear = RTCRayN_tnear(ray, args->N, i), tFar = RTCRayN_tfar(ray, args->N, i);
    if (!reflection::intersect(e, o, d, tNear, tFar, t)) continue;
    const glm::vec3 normal = reflection::normalAt(e, o + t * d);
    RTCRayN_tfar(ray, args->N, i) = t;
    RTCHitN_Ng_x(hit, args->N, i) = normal.x;
    RTCHitN_Ng_y(hit, args->N, i) = normal.y;
    RTCHitN_Ng_z(hit, args->N, i) = normal.z;
    RTCHitN_u(hit, args->N, i) = 0.0f;
    RTCHitN_v(hit, args->N, i) = 0.0f;
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

void occludedN(const RTCOccludedFunctionNArguments* args) {
  const reflection::Ellipsoid& e = ellipsoidOf(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    float t = 0.0f;
    if (reflection::intersect(e, origin(args->ray, args->N, i), direction(args->ray, args->N, i),
                              RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i), t)) {
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();  // Embree's "occluded"
    }
  }
}

}  // namespace

RTCGeometry newEllipsoidGeometry(RTCDevice device, const reflection::Ellipsoid* ellipsoid) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(geometry, 1);
  rtcSetGeometryUserData(geometry, const_cast<reflection::Ellipsoid*>(ellipsoid));
  rtcSetGeometryBoundsFunction(geometry, &bounds, nullptr);
  rtcSetGeometryIntersectFunction(geometry, &intersectN);
  rtcSetGeometryOccludedFunction(geometry, &occludedN);
  rtcCommitGeometry(geometry);
  return geometry;
}

}  // namespace spec::reference

#include "reflection/reference/embree_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "engine/base/error.h"
#include "reflection/reference/analytic_geometry.h"
#include "reflection/shape/embree_ray.h"

namespace spec::reference {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

bool withinReach(const glm::vec3& v) {
  return glm::all(glm::lessThanEqual(glm::abs(v), glm::vec3(kMaxReferenceCoordinate)));
}

std::string coordinateLimit() {
  char text[96];
  std::snprintf(text, sizeof(text), "beyond the reference's coordinate range |x| <= %.0e", double(kMaxReferenceCoordinate));
  return text;
}

// The diagonal of [lo, hi] (0 when empty), summed in double so no square overflows.
float diagonal(const glm::vec3& lo, const glm::vec3& hi) {
  return lo.x > hi.x ? 0.0f : float(glm::length(glm::dvec3(hi) - glm::dvec3(lo)));
}

std::string instanceLabel(const scene::Scene& scene, uint32_t index) {
  const std::string& name = scene.instances[index].name;
  return "instance " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

}  // namespace

EmbreeScene::EmbreeScene(const scene::Scene& scene, int threads) : device_(threads) {
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    if (scene.instances[i].mesh >= scene.meshes.size())
      fail(instanceLabel(scene, i), "mesh " + std::to_string(scene.instances[i].mesh) + " out of range (" +
                                        std::to_string(scene.meshes.size()) + " meshes)");
  }
  geometries_.resize(scene.instances.size());
  for (const reflection::ReflectorSurface& surface : reflection::findReflectors(scene)) {
    InstanceGeometry& geometry = geometries_[surface.instance];
    geometry.reflector = true;
    geometry.analytic = surface.shape != scene::ReflectorShape::Mesh;
    geometry.ellipsoid = surface.ellipsoid;
    const reflection::Ellipsoid& e = surface.ellipsoid;
    const bool valid =
        finite(e.center) && finite(e.radii) && glm::all(glm::greaterThan(e.radii, glm::vec3(0.0f)));
    if (geometry.analytic && !valid)
      fail(instanceLabel(scene, surface.instance), "its fitted sphere or ellipsoid is not finite");
    const float largest = std::max({e.radii.x, e.radii.y, e.radii.z});
    if (geometry.analytic && !withinReach(glm::abs(e.center) + largest))
      fail(instanceLabel(scene, surface.instance), "its fitted sphere or ellipsoid lies " + coordinateLimit());
  }
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (uint32_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceGeometry& geometry = geometries_[i];
    if (geometry.analytic) {
      const reflection::Ellipsoid& e = geometry.ellipsoid;
      const float largest = std::max({e.radii.x, e.radii.y, e.radii.z});
      lo = glm::min(lo, e.center - largest);
      hi = glm::max(hi, e.center + largest);
      continue;
    }
    bakeTriangles(scene, i);
    for (const glm::vec3& p : geometry.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  size_ = diagonal(lo, hi);

  scene_.reset(rtcNewScene(device_.handle()));
  device_.check("creating the scene");
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);
  for (uint32_t i = 0; i < geometries_.size(); ++i) {
    if (geometries_[i].analytic) {
      RTCGeometry geometry = newEllipsoidGeometry(device_.handle(), &geometries_[i].ellipsoid);
      rtcAttachGeometryByID(scene_.get(), geometry, i);
      rtcReleaseGeometry(geometry);
    } else if (!geometries_[i].indices.empty()) {
      attachTriangles(i);
    }
    device_.check("adding " + instanceLabel(scene, i));
  }
  rtcCommitScene(scene_.get());
  device_.check("building the scene");
}

void EmbreeScene::bakeTriangles(const scene::Scene& scene, uint32_t index) {
  const scene::Instance& instance = scene.instances[index];
  const std::string label = instanceLabel(scene, index);
  const scene::Mesh& mesh = scene.meshes[instance.mesh];
  if (mesh.indices.size() % 3 != 0)
    fail(label, "mesh index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3");
  for (size_t k = 0; k < mesh.indices.size(); ++k) {
    if (mesh.indices[k] >= mesh.vertices.size())
      fail(label, "index " + std::to_string(k) + " = " + std::to_string(mesh.indices[k]) + " out of range (" +
                      std::to_string(mesh.vertices.size()) + " vertices)");
  }
  const glm::mat3 linear(instance.transform);
  const float determinant = glm::determinant(linear);
  // The rasterizer's packing rejects the same transforms (|det| <= 1e-12).
  const bool invertible = std::abs(determinant) > 1.0e-12f && std::isfinite(determinant);
  if (!invertible || !finite(glm::vec3(instance.transform[3])))
    fail(label, "transform is singular or not finite");
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));

  InstanceGeometry& geometry = geometries_[index];
  geometry.windingSign = determinant < 0.0f ? -1.0f : 1.0f;
  geometry.indices = mesh.indices;
  geometry.positions.reserve(mesh.vertices.size());
  geometry.normals.reserve(mesh.vertices.size());
  geometry.uvs.reserve(mesh.vertices.size());
  for (size_t k = 0; k < mesh.vertices.size(); ++k) {
    const scene::Vertex& v = mesh.vertices[k];
    const glm::vec3 position = glm::vec3(instance.transform * glm::vec4(v.position, 1.0f));
    if (!finite(position) || !finite(v.normal) || !finite(v.uv))
      fail(label, "vertex " + std::to_string(k) + " of mesh " + std::to_string(instance.mesh) +
                      " has a non-finite position, normal or uv");
    if (!withinReach(position))
      fail(label, "vertex " + std::to_string(k) + " of mesh " + std::to_string(instance.mesh) + " lies " +
                      coordinateLimit());
    // A zero normal stays zero; shading then falls back to the geometric normal.
    const glm::vec3 normal = normalMatrix * v.normal;
    const float length = glm::length(normal);
    geometry.positions.push_back(position);
    geometry.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f));
    geometry.uvs.push_back(v.uv);
  }
}

void EmbreeScene::attachTriangles(uint32_t index) {
  const InstanceGeometry& geometry = geometries_[index];
  RTCGeometry mesh = rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree-allocated buffers carry the padding its SIMD loads need.
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(glm::vec3), geometry.positions.size()));
  auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
      mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), geometry.indices.size() / 3));
  if (vertices && triangles) {
    std::memcpy(vertices, geometry.positions.data(), geometry.positions.size() * sizeof(glm::vec3));
    std::memcpy(triangles, geometry.indices.data(), geometry.indices.size() * sizeof(uint32_t));
    rtcCommitGeometry(mesh);
    rtcAttachGeometryByID(scene_.get(), mesh, index);
  }
  rtcReleaseGeometry(mesh);
}

bool EmbreeScene::intersect(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar,
                            SurfaceHit& hit) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query = reflection::makeEmbreeRayHit(origin, direction, tNear, tFar);
  rtcIntersect1(scene_.get(), &context, &query);
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;

  hit.t = query.ray.tfar;
  hit.instance = query.hit.geomID;
  const InstanceGeometry& geometry = geometries_[hit.instance];
  if (geometry.analytic) {
    hit.position = origin + hit.t * direction;
    hit.geometricNormal = reflection::normalAt(geometry.ellipsoid, hit.position);
    hit.shadingNormal = hit.geometricNormal;
    hit.uv = glm::vec2(0.0f);
  } else {
    fillTriangleHit(query.hit, hit);
  }
  return true;
}

void EmbreeScene::fillTriangleHit(const RTCHit& rtcHit, SurfaceHit& hit) const {
  const InstanceGeometry& geometry = geometries_[rtcHit.geomID];
  const uint32_t* corner = &geometry.indices[size_t(rtcHit.primID) * 3];
  // Embree's barycentrics: p = (1 - u - v) p0 + u p1 + v p2; the same weights
  // the rasterizer's perspective-correct interpolation gives at this point.
  const float u = rtcHit.u, v = rtcHit.v, w = 1.0f - rtcHit.u - rtcHit.v;
  const glm::vec3& p0 = geometry.positions[corner[0]];
  const glm::vec3& p1 = geometry.positions[corner[1]];
  const glm::vec3& p2 = geometry.positions[corner[2]];
  hit.position = w * p0 + u * p1 + v * p2;
  const glm::vec3 faceNormal = geometry.windingSign * glm::cross(p1 - p0, p2 - p0);
  const glm::vec3 normal =
      w * geometry.normals[corner[0]] + u * geometry.normals[corner[1]] + v * geometry.normals[corner[2]];
  const float faceLength = glm::length(faceNormal);
  const float length = glm::length(normal);
  // A sliver that Embree still hit has no usable face normal: trust the vertex
  // normals, and the other way round for zero vertex normals.
  const glm::vec3 fallback = length > 1e-12f ? normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
  hit.geometricNormal = faceLength > 1e-20f ? faceNormal / faceLength : fallback;
  hit.shadingNormal = length > 1e-12f ? normal / length : hit.geometricNormal;
  hit.uv = w * geometry.uvs[corner[0]] + u * geometry.uvs[corner[1]] + v * geometry.uvs[corner[2]];
}

bool EmbreeScene::occluded(const glm::vec3& origin, const glm::vec3& direction, float tFar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray = reflection::makeEmbreeRay(origin, direction, 0.0f, tFar);
  rtcOccluded1(scene_.get(), &context, &ray);
  return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace spec::reference

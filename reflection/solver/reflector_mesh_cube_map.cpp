// buildCubeMapFromMesh: r and grad r of a star-shaped mesh, by one Embree ray
// from O through every texel centre.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <embree3/rtcore.h>

#include "engine/base/error.h"
#include "engine/gpu/scope_exit.h"
#include "reflection/shape/embree_ray.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::reflection {
namespace {

std::string describe(const glm::vec3& d) {
  char text[96];
  std::snprintf(text, sizeof(text), "(%.4f, %.4f, %.4f)", d.x, d.y, d.z);
  return text;
}

struct Hit {
  bool found = false;
  float t = 0.0f;
  uint32_t triangle = 0;
  float u = 0.0f, v = 0.0f;
  glm::vec3 geometricNormal{0.0f};
};

Hit castRay(RTCScene scene, const glm::vec3& origin, const glm::vec3& direction, float tNear) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query = makeEmbreeRayHit(origin, direction, tNear, INFINITY);
  rtcIntersect1(scene, &context, &query);
  Hit hit;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.found = true;
  hit.t = query.ray.tfar;
  hit.triangle = query.hit.primID;
  hit.u = query.hit.u;
  hit.v = query.hit.v;
  hit.geometricNormal = glm::vec3(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z);
  return hit;
}

}  // namespace

ReflectorCubeMap buildCubeMapFromMesh(const scene::Scene& scene, uint32_t instanceIndex, const glm::vec3& origin,
                                      uint32_t faceSize) {
  if (instanceIndex >= scene.instances.size())
    fail("reflector", "instance " + std::to_string(instanceIndex) + " does not exist");
  const scene::Instance& instance = scene.instances[instanceIndex];
  if (instance.mesh >= scene.meshes.size()) fail(instance.name, "mesh index out of range");
  const scene::Mesh& mesh = scene.meshes[instance.mesh];
  if (mesh.indices.size() < 3 || mesh.indices.size() % 3 != 0)
    fail(instance.name, "reflector mesh has no triangle list");
  for (uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) fail(instance.name, "reflector mesh index out of range");
  }

  // World-space positions and normals of the instance.
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(instance.transform)));
  std::vector<glm::vec3> normals(mesh.vertices.size());
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) fail("embree", "cannot create a device");
  RTCScene rtScene = rtcNewScene(device);
  const gpu::ScopeExit release([&] {
    rtcReleaseScene(rtScene);
    rtcReleaseDevice(device);
  });
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3 p = glm::vec3(instance.transform * glm::vec4(mesh.vertices[i].position, 1.0f));
    positions[3 * i] = p.x;
    positions[3 * i + 1] = p.y;
    positions[3 * i + 2] = p.z;
    normals[i] = normalMatrix * mesh.vertices[i].normal;
  }
  auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), mesh.indices.size() / 3));
  std::copy(mesh.indices.begin(), mesh.indices.end(), triangles);
  rtcSetSceneFlags(rtScene, RTC_SCENE_FLAG_ROBUST);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(rtScene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(rtScene);

  return fillCubeMap(faceSize, origin, [&](const glm::vec3& d) {
    const Hit hit = castRay(rtScene, origin, d, 0.0f);
    if (!hit.found) fail(instance.name, "the ray from O towards " + describe(d) + " misses the mesh: O is not enclosed");
    if (castRay(rtScene, origin, d, hit.t * (1.0f + 1e-4f) + 1e-6f).found)
      fail(instance.name, "not star-shaped around O: the ray towards " + describe(d) + " meets the surface twice");
    // Smooth normal from the vertex normals; the facet's where they are unusable.
    const uint32_t* corner = &mesh.indices[3 * size_t(hit.triangle)];
    glm::vec3 n = (1.0f - hit.u - hit.v) * normals[corner[0]] + hit.u * normals[corner[1]] + hit.v * normals[corner[2]];
    if (!(glm::dot(n, d) > 1e-3f * glm::length(n))) n = glm::dot(hit.geometricNormal, d) > 0.0f ? hit.geometricNormal : -hit.geometricNormal;
    n = glm::normalize(n);
    const float nd = glm::max(glm::dot(n, d), 1e-4f);
    const glm::vec3 gradient = -hit.t * (n - glm::dot(n, d) * d) / nd;
    return glm::vec4(hit.t, gradient);
  });
}

}  // namespace spec::reflection

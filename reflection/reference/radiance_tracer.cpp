#include "reflection/reference/radiance_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reflection/reference/texture_sampler.h"

namespace spec::reference {

float surfaceOffset(const glm::vec3& position, float sceneSize) {
  const float magnitude = std::max({std::abs(position.x), std::abs(position.y), std::abs(position.z)});
  const float sceneRelative = 1e-5f * sceneSize + 32.0f * std::numeric_limits<float>::epsilon() * magnitude;
  return std::min(sceneRelative, 1e-4f * std::max(1.0f, magnitude));
}

RadianceTracer::RadianceTracer(const scene::Scene& scene, const EmbreeScene& embree,
                               std::vector<gpu_shared::LightData> lights, int bounces)
    : scene_(scene), embree_(embree), lights_(std::move(lights)), bounces_(bounces) {}

glm::vec3 RadianceTracer::radiance(const glm::vec3& origin, const glm::vec3& direction, float tNear,
                                   float tFar, FirstHit* firstHit) const {
  return trace(origin, direction, tNear, tFar, 0, firstHit);
}

RadianceTracer::SurfaceMaterial RadianceTracer::materialAt(const SurfaceHit& hit) const {
  const scene::Material& material = scene_.materials[scene_.instances[hit.instance].material];
  glm::vec4 base = material.baseColorFactor;
  if (material.baseColorTexture >= 0)
    base *= sampleBaseColor(scene_.textures[size_t(material.baseColorTexture)], hit.uv);
  return {glm::vec3(base), material.metallic, material.roughness, material.emissive};
}

glm::vec3 RadianceTracer::directLight(const SurfaceHit& hit, const glm::vec3& n, const glm::vec3& v,
                                      const glm::vec3& shadowOrigin, const SurfaceMaterial& material,
                                      uint32_t& shadowedLights) const {
  glm::vec3 sum(0.0f);
  for (size_t index = 0; index < lights_.size(); ++index) {
    const gpu_shared::LightData& light = lights_[index];
    const glm::vec3 contribution = gpu_shared::shadeLight(light, hit.position, n, v, material.baseColor,
                                                          material.metallic, material.roughness);
    if (contribution == glm::vec3(0.0f)) continue;  // back-facing or outside the cone: no shadow ray
    const glm::vec3 l = gpu_shared::lightDirection(light, hit.position);
    // Stop just short of a point or spot light so it cannot shadow itself.
    const float distance = gpu_shared::lightDistance(light, shadowOrigin);
    const float tFar =
        distance >= 1.0e30f ? std::numeric_limits<float>::infinity() : distance * (1.0f - 1e-5f);
    if (!embree_.occluded(shadowOrigin, l, tFar)) {
      sum += contribution;
    } else if (index < 32) {
      shadowedLights |= 1u << index;
    }
  }
  return sum;
}

glm::vec3 RadianceTracer::trace(const glm::vec3& origin, const glm::vec3& direction, float tNear, float tFar,
                                int depth, FirstHit* firstHit) const {
  SurfaceHit hit;
  if (!embree_.intersect(origin, direction, tNear, tFar, hit)) {
    if (firstHit) *firstHit = FirstHit{};
    return glm::vec3(0.0f);
  }

  // Two-sided: seen from behind, both normals turn towards the viewer.
  const glm::vec3 v = -direction;
  glm::vec3 geometric = hit.geometricNormal;
  glm::vec3 n = hit.shadingNormal;
  if (glm::dot(geometric, v) < 0.0f) {
    geometric = -geometric;
    n = -n;
  }
  const glm::vec3 offsetOrigin = hit.position + surfaceOffset(hit.position, embree_.size()) * geometric;

  const SurfaceMaterial material = materialAt(hit);
  uint32_t shadowedLights = 0;
  glm::vec3 radiance = material.emissive + directLight(hit, n, v, offsetOrigin, material, shadowedLights);
  if (firstHit) *firstHit = FirstHit{hit.instance + 1, shadowedLights};
  if (depth < bounces_ && embree_.isReflector(hit.instance)) {
    const glm::vec3 reflected = glm::normalize(glm::reflect(direction, n));
    const glm::vec3 reflectance =
        gpu_shared::mirrorReflectance(material.baseColor, material.metallic, glm::dot(n, v));
    radiance += reflectance * trace(offsetOrigin, reflected, 0.0f, std::numeric_limits<float>::infinity(),
                                    depth + 1, nullptr);
  }
  return radiance;
}

}  // namespace spec::reference

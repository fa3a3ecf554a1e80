#include "reflection/reference/reference_input.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/base/error.h"
#include "reflection/reference/embree_scene.h"

namespace spec::reference {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

std::string named(const std::string& kind, size_t index, const std::string& name) {
  return kind + " " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

void checkOptions(const ReferenceOptions& options) {
  if (options.width == 0 || options.height == 0)
    fail("reference options", "image size " + std::to_string(options.width) + "x" +
                                  std::to_string(options.height) + " is empty");
  if (options.width > 65536 || options.height > 65536)
    fail("reference options", "image size " + std::to_string(options.width) + "x" +
                                  std::to_string(options.height) + " exceeds 65536 per side");
  if (options.bounces < 0)
    fail("reference options", "bounces " + std::to_string(options.bounces) + " is negative");
  if (options.threads < 0)
    fail("reference options", "threads " + std::to_string(options.threads) + " is negative");
}

void checkCamera(const scene::Camera& camera) {
  const std::string label = "camera" + (camera.name.empty() ? "" : " '" + camera.name + "'");
  if (!finite(camera.eye) || !finite(camera.target) || !finite(camera.up))
    fail(label, "eye, target or up is not finite");
  const float farthest = std::max({std::abs(camera.eye.x), std::abs(camera.eye.y), std::abs(camera.eye.z)});
  if (farthest > kMaxReferenceCoordinate) {
    char text[160];
    std::snprintf(text, sizeof(text), "eye coordinate %.3g is beyond the reference's range |x| <= %.0e (Embree's rays)",
                  double(farthest), double(kMaxReferenceCoordinate));
    fail(label, text);
  }
  const glm::vec3 forward = camera.target - camera.eye;
  if (glm::length(forward) == 0.0f) fail(label, "eye and target coincide");
  if (glm::length(glm::cross(glm::normalize(forward), camera.up)) < 1e-6f)
    fail(label, "up is parallel to the view direction");
  if (!(camera.znear > 0.0f && camera.zfar > camera.znear && std::isfinite(camera.zfar)))
    fail(label, "near " + std::to_string(camera.znear) + " and far " + std::to_string(camera.zfar) +
                    " need 0 < near < far");
  if (!(camera.yfovDegrees > 0.0f && camera.yfovDegrees < 180.0f))
    fail(label, "vertical field of view " + std::to_string(camera.yfovDegrees) +
                    " is outside (0, 180) degrees");
}

void checkLights(const scene::Scene& scene) {
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const scene::Light& light = scene.lights[i];
    const std::string label = named("light", i, light.name);
    if (!finite(light.color) || !std::isfinite(light.intensity) || !finite(light.position) ||
        !finite(light.direction) || !std::isfinite(light.range) || !std::isfinite(light.innerConeAngle) ||
        !std::isfinite(light.outerConeAngle))
      fail(label, "has a non-finite value");
    if (light.intensity < 0.0f || light.range < 0.0f) fail(label, "intensity or range is negative");
    if (light.type != scene::LightType::Point && glm::length(light.direction) < 1.0e-6f)
      fail(label, "direction is zero");
    if (light.type == scene::LightType::Spot &&
        !(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle &&
          light.outerConeAngle <= 1.5707964f))
      fail(label, "cone angles need 0 <= inner < outer <= pi/2");
  }
}

void checkMaterials(const scene::Scene& scene) {
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const scene::Instance& instance = scene.instances[i];
    if (instance.material >= scene.materials.size())
      fail(named("instance", i, instance.name),
           "material " + std::to_string(instance.material) + " out of range (" +
               std::to_string(scene.materials.size()) + " materials)");
  }
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const scene::Material& material = scene.materials[i];
    const std::string label = named("material", i, material.name);
    if (!finite(material.baseColorFactor) || !std::isfinite(material.metallic) ||
        !std::isfinite(material.roughness) || !finite(material.emissive))
      fail(label, "has a non-finite factor");
    if (!(material.metallic >= 0.0f && material.metallic <= 1.0f && material.roughness >= 0.0f &&
          material.roughness <= 1.0f))
      fail(label, "metallic or roughness outside [0, 1]");
    if (material.baseColorTexture < -1)
      fail(label, "base colour texture " + std::to_string(material.baseColorTexture) + " is negative");
    if (material.baseColorTexture < 0) continue;
    if (size_t(material.baseColorTexture) >= scene.textures.size())
      fail(label, "base colour texture " + std::to_string(material.baseColorTexture) + " out of range (" +
                      std::to_string(scene.textures.size()) + " textures)");
    const scene::Texture& texture = scene.textures[size_t(material.baseColorTexture)];
    if (texture.width == 0 || texture.height == 0 ||
        texture.rgba8.size() != size_t(texture.width) * texture.height * 4)
      fail(named("texture", size_t(material.baseColorTexture), texture.name),
           "size " + std::to_string(texture.width) + "x" + std::to_string(texture.height) +
               " does not match its " + std::to_string(texture.rgba8.size()) + " bytes of RGBA8");
  }
}

}  // namespace

void validateReferenceInput(const scene::Scene& scene, const scene::Camera& camera,
                            const ReferenceOptions& options) {
  checkOptions(options);
  checkCamera(camera);
  checkLights(scene);
  checkMaterials(scene);
}

}  // namespace spec::reference

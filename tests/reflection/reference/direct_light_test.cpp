// Known answers for direct lighting: a diffuse plane under a point light has
// the analytic radiance, and an occluder leaves exactly zero light behind it.
// Expected values are computed here in double precision from the formulas,
// independently of shaders/shared/shading.h.
#include <cmath>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "failure_images.h"
#include "pixel_checks.h"
#include "reflection/reference/reference_renderer.h"
#include "test_scenes.h"

namespace spec::reference {
namespace {

using glm::dvec3;
constexpr double kPi = 3.14159265358979323846;

// glTF's BRDF for a dielectric of roughness 1 (alpha = 1, so GGX's D = 1/pi
// and the height-correlated Smith visibility is 0.5 / (n.l + n.v)), times n.l,
// times the point light's irradiance I / d^2.
dvec3 planeRadiance(const dvec3& albedo, const dvec3& p, const dvec3& v, const dvec3& lightPosition,
                    const dvec3& lightIntensity) {
  const dvec3 n(0.0, 1.0, 0.0);
  const dvec3 toLight = lightPosition - p;
  const double d2 = glm::dot(toLight, toLight);
  const dvec3 l = toLight / std::sqrt(d2);
  const double nl = glm::dot(n, l), nv = glm::dot(n, v);
  if (nl <= 0.0 || nv <= 0.0) return dvec3(0.0);
  const double vh = glm::dot(v, glm::normalize(l + v));
  const double fresnel = 0.04 + 0.96 * std::pow(1.0 - vh, 5.0);
  const double specular = fresnel * (1.0 / kPi) * 0.5 / (nl + nv);
  return (albedo / kPi + dvec3(specular)) * nl * lightIntensity / d2;
}

struct PlaneHit {
  bool hit = false;
  bool nearEdge = false;  // too close to the quad's border or the horizon to judge
  dvec3 point{0.0};
};

// The primary ray of pixel (x, y) against the quad y = 0, |x|, |z| < half.
PlaneHit hitPlane(const scene::Camera& camera, uint32_t w, uint32_t h, uint32_t x, uint32_t y, double half) {
  const scene::Ray ray = scene::primaryRay(camera, w, h, float(x) + 0.5f, float(y) + 0.5f);
  const dvec3 o(ray.origin), d(ray.direction);
  PlaneHit result;
  if (d.y > -1e-3) {
    result.nearEdge = d.y > -1e-2;
    return result;
  }
  result.point = o + (-o.y / d.y) * d;
  const double border = std::max(std::abs(result.point.x), std::abs(result.point.z));
  result.hit = border < half;
  result.nearEdge = std::abs(border - half) < 0.05 * half;
  return result;
}

TEST(ReferenceDirectLight, DiffusePlaneUnderPointLightMatchesAnalyticRadiance) {
  const glm::vec3 albedo(0.5f, 0.25f, 0.8f);
  const glm::vec3 lightPosition(0.5f, 2.0f, -0.3f);
  const glm::vec3 lightColor(1.0f, 0.9f, 0.8f);
  const float intensity = 8.0f;
  const float half = 10.0f;
  scene::Scene scene;
  test::addInstance(scene, test::makeQuad(glm::vec3(0.0f), {1, 0, 0}, {0, 0, -1}, half, half),
                    test::diffuseMaterial(albedo));
  scene.lights.push_back(test::pointLight(lightPosition, intensity, lightColor));
  const scene::Camera camera = test::lookAt({0.0f, 1.5f, 3.0f}, {0.0f, 0.0f, -1.0f}, 60.0f);

  ReferenceOptions options;
  options.width = 96;
  options.height = 64;
  options.progress = false;
  const ReferenceResult result = renderReference(scene, camera, options);
  ASSERT_EQ(result.image.width, 96u);
  ASSERT_EQ(result.image.height, 64u);

  image::ImageRGBA expected(options.width, options.height);
  test::PixelChecks checks;
  int checked = 0, background = 0;
  for (uint32_t y = 0; y < options.height; ++y) {
    for (uint32_t x = 0; x < options.width; ++x) {
      const PlaneHit hit = hitPlane(camera, options.width, options.height, x, y, half);
      if (hit.nearEdge) {
        expected.at(x, y) = result.image.at(x, y);
        continue;
      }
      const glm::vec4 actual = result.image.at(x, y);
      if (!hit.hit) {
        ++background;
        checks.expectTrue(actual == glm::vec4(0.0f), x, y, "background is not 0");
        continue;
      }
      const scene::Ray ray = scene::primaryRay(camera, options.width, options.height, x + 0.5f, y + 0.5f);
      const dvec3 want = planeRadiance(dvec3(albedo), hit.point, -dvec3(ray.direction), dvec3(lightPosition),
                                       dvec3(lightColor) * double(intensity));
      expected.at(x, y) = glm::vec4(glm::vec3(want), 1.0f);
      ++checked;
      checks.expectNear(x, y, actual, want, 2e-4, 1e-7);
      checks.expectTrue(actual.a == 1.0f, x, y, "alpha is not 1 on a hit");
    }
  }
  EXPECT_EQ(checks.mismatches(), 0);
  EXPECT_GT(checked, 3000);
  EXPECT_GT(background, 200);  // the horizon is in view: misses are black
  test::writeImagesOnFailure("plane", result.image, expected);
}

TEST(ReferenceDirectLight, OccluderCastsAnExactHardShadow) {
  const float half = 4.0f;
  const glm::vec3 lightPosition(0.0f, 3.0f, 0.0f);
  const glm::vec3 occluderCenter(0.3f, 1.5f, 0.0f);
  const float occluderHalf = 0.4f;
  scene::Scene scene;
  const glm::vec3 right(1, 0, 0), up(0, 0, -1);
  const uint32_t plane = test::addInstance(scene, test::makeQuad(glm::vec3(0.0f), right, up, half, half),
                                           test::diffuseMaterial({0.7f, 0.7f, 0.7f}));
  const scene::Mesh occluderQuad = test::makeQuad(occluderCenter, right, up, occluderHalf, occluderHalf);
  const uint32_t occluder = test::addInstance(scene, occluderQuad, test::diffuseMaterial({0.2f, 0.9f, 0.2f}));
  scene.lights.push_back(test::pointLight(lightPosition, 20.0f));
  const scene::Camera camera = test::lookAt({0.0f, 4.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 50.0f);

  ReferenceOptions options;
  options.width = 80;
  options.height = 80;
  options.progress = false;
  options.instanceIds = true;
  options.shadowedLights = true;
  const ReferenceResult result = renderReference(scene, camera, options);
  ASSERT_EQ(result.instanceIds.size(), size_t(80 * 80));
  ASSERT_EQ(result.shadowedLights.size(), size_t(80 * 80));

  test::PixelChecks checks;
  int shadowed = 0, lit = 0, occluderPixels = 0;
  for (uint32_t y = 0; y < options.height; ++y) {
    for (uint32_t x = 0; x < options.width; ++x) {
      const scene::Ray ray = scene::primaryRay(camera, options.width, options.height, x + 0.5f, y + 0.5f);
      const dvec3 o(ray.origin), d(ray.direction);
      // Which surface the camera sees first, predicted analytically.
      const dvec3 onOccluder = o + ((occluderCenter.y - o.y) / d.y) * d;
      const double occluderBorder =
          std::max(std::abs(onOccluder.x - occluderCenter.x), std::abs(onOccluder.z));
      if (std::abs(occluderBorder - occluderHalf) < 0.01) continue;
      const uint32_t id = result.instanceIds[size_t(y) * options.width + x];
      if (occluderBorder < occluderHalf) {
        checks.expectTrue(id == occluder + 1, x, y, "id " + std::to_string(id) + ", expected the occluder");
        ++occluderPixels;
        continue;
      }
      const PlaneHit hit = hitPlane(camera, options.width, options.height, x, y, half);
      if (hit.nearEdge) continue;
      checks.expectTrue(id == (hit.hit ? plane + 1 : 0u), x, y,
                        "id " + std::to_string(id) + ", expected the plane or 0");
      if (!hit.hit) continue;
      // Does the segment from the plane point to the light cross the occluder?
      const dvec3 toLight = dvec3(lightPosition) - hit.point;
      const dvec3 crossing = hit.point + ((occluderCenter.y - hit.point.y) / toLight.y) * toLight;
      const double border = std::max(std::abs(crossing.x - occluderCenter.x), std::abs(crossing.z));
      if (std::abs(border - occluderHalf) < 0.01) continue;
      const glm::vec3 radiance(result.image.at(x, y));
      const uint32_t shadowBits = result.shadowedLights[size_t(y) * options.width + x];
      checks.expectTrue(shadowBits == (border < occluderHalf ? 1u : 0u), x, y,
                        "shadowed-light bits " + std::to_string(shadowBits));
      if (border < occluderHalf) {
        ++shadowed;
        checks.expectTrue(radiance == glm::vec3(0.0f), x, y, "in shadow but lit");
      } else {
        ++lit;
        const dvec3 want = planeRadiance(dvec3(0.7), hit.point, -d, dvec3(lightPosition), dvec3(20.0));
        checks.expectNear(x, y, radiance, want, 2e-4, 1e-7);
      }
    }
  }
  EXPECT_EQ(checks.mismatches(), 0);
  EXPECT_GT(shadowed, 100);
  EXPECT_GT(lit, 1000);
  EXPECT_GT(occluderPixels, 100);
}

}  // namespace
}  // namespace spec::reference

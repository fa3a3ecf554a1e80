// Known answers for exact mirror reflections: an analytic mirror sphere shows a
// uniform emissive plane at exactly the pixels the reflection law predicts,
// with Schlick's reflectance; rays between two facing mirrors gain one term
// of the predicted geometric series per bounce; an analytic ellipsoid covers
// the pixels its equation predicts. Expected values are computed here in
// double precision.
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "engine/scene/procedural.h"
#include "failure_images.h"
#include "pixel_checks.h"
#include "reflection/reference/reference_renderer.h"
#include "test_scenes.h"

namespace spec::reference {
namespace {

using glm::dvec3;

// Schlick's Fresnel of a metal (F0 = base colour).
dvec3 metalReflectance(const dvec3& base, double cosTheta) {
  return base + (dvec3(1.0) - base) * std::pow(1.0 - cosTheta, 5.0);
}

ReferenceOptions smallOptions(uint32_t width, uint32_t height) {
  ReferenceOptions options;
  options.width = width;
  options.height = height;
  options.progress = false;
  return options;
}

TEST(ReferenceMirror, SphereReflectsUniformPlaneAtPredictedPixels) {
  const dvec3 base(0.9, 0.7, 0.5);
  const glm::vec3 emission(2.0f, 6.0f, 3.0f);
  const double planeZ = 8.0, planeHalf = 3.0, radius = 1.0;
  scene::Scene scene;
  test::addInstance(scene, test::makeOctahedron(float(radius)), test::mirrorMaterial(glm::vec3(base)),
                    glm::mat4(1.0f), scene::ReflectorShape::Sphere);
  const float side = float(planeHalf);
  test::addInstance(scene, test::makeQuad({0.0f, 0.0f, float(planeZ)}, {-1, 0, 0}, {0, 1, 0}, side, side),
                    test::emissiveMaterial(emission));
  const scene::Camera camera = test::lookAt({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f);
  const ReferenceOptions options = smallOptions(96, 96);
  const ReferenceResult result = renderReference(scene, camera, options);

  image::ImageRGBA expected(options.width, options.height);
  test::PixelChecks checks;
  int reflecting = 0, sphereDark = 0, background = 0;
  for (uint32_t y = 0; y < options.height; ++y) {
    for (uint32_t x = 0; x < options.width; ++x) {
      const scene::Ray ray = scene::primaryRay(camera, options.width, options.height, x + 0.5f, y + 0.5f);
      const dvec3 o(ray.origin), d(ray.direction);
      const glm::vec3 actual(result.image.at(x, y));
      // |o + t d|^2 = r^2 with |d| = 1.
      const double b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
      const double discriminant = b * b - c;
      if (std::abs(discriminant) < 2e-2) {  // silhouette: too close to call
        expected.at(x, y) = result.image.at(x, y);
        continue;
      }
      dvec3 want(0.0);
      if (discriminant < 0.0) {
        ++background;
      } else {
        const dvec3 p = o + (-b - std::sqrt(discriminant)) * d;
        const dvec3 n = p / radius;
        const double cosTheta = -glm::dot(n, d);
        const dvec3 r = d + 2.0 * cosTheta * n;
        const double s = r.z > 1e-9 ? (planeZ - p.z) / r.z : -1.0;
        const dvec3 q = p + s * r;
        const double border = std::max(std::abs(q.x), std::abs(q.y));
        if (s > 0.0 && std::abs(border - planeHalf) < 0.02 * planeHalf) {
          expected.at(x, y) = result.image.at(x, y);
          continue;
        }
        if (s > 0.0 && border < planeHalf) {
          want = metalReflectance(base, cosTheta) * dvec3(emission);
          ++reflecting;
        } else {
          ++sphereDark;
        }
      }
      expected.at(x, y) = glm::vec4(glm::vec3(want), 1.0f);
      checks.expectNear(x, y, actual, want, 1e-4, 1e-7);
    }
  }
  EXPECT_EQ(checks.mismatches(), 0);
  EXPECT_GT(reflecting, 150);
  EXPECT_GT(sphereDark, 300);  // reflected rays that miss the plane see black
  EXPECT_GT(background, 1000);
  test::writeImagesOnFailure("sphere", result.image, expected);
}

// The same mirror sphere as a tessellated mesh reflector (shape Mesh,
// interpolated normals) reflects a two-coloured plane nearly as the analytic
// sphere does: they differ only where the chord-level offset of the facets
// moves a reflected ray across a colour border or the silhouette. Facet
// normals would break the reflection into blocks and fail this.
TEST(ReferenceMirror, MeshSphereReflectorApproachesTheAnalyticSphere) {
  const glm::vec3 base(0.9f, 0.7f, 0.5f);
  auto render = [&](scene::ReflectorShape shape) {
    scene::Scene scene;
    test::addInstance(scene, scene::makeUvSphere(1.0f, 64, 32), test::mirrorMaterial(base), glm::mat4(1.0f),
                      shape);
    // Four colours meeting at (0.8, -0.5), off the view's symmetry planes.
    const float splitX = 0.8f, splitY = -0.5f, edge = 3.0f;
    for (int quadrant = 0; quadrant < 4; ++quadrant) {
      const float x0 = quadrant & 1 ? splitX : -edge, x1 = quadrant & 1 ? edge : splitX;
      const float y0 = quadrant & 2 ? splitY : -edge, y1 = quadrant & 2 ? edge : splitY;
      const glm::vec3 center(0.5f * (x0 + x1), 0.5f * (y0 + y1), 8.0f);
      const glm::vec3 emission(quadrant & 1 ? 6.0f : 1.0f, quadrant & 2 ? 6.0f : 1.0f, 2.0f);
      test::addInstance(scene, test::makeQuad(center, {-1, 0, 0}, {0, 1, 0}, 0.5f * (x1 - x0), 0.5f * (y1 - y0)),
                        test::emissiveMaterial(emission));
    }
    return renderReference(scene, test::lookAt({0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, 40.0f),
                           smallOptions(128, 128));
  };
  const ReferenceResult analytic = render(scene::ReflectorShape::Sphere);
  const ReferenceResult mesh = render(scene::ReflectorShape::Mesh);
  // Over the pixels where either shows a reflection of the plane.
  int close = 0, reflecting = 0;
  for (size_t i = 0; i < analytic.image.pixels.size(); ++i) {
    const glm::vec3 a(analytic.image.pixels[i]), m(mesh.image.pixels[i]);
    if (a == glm::vec3(0.0f) && m == glm::vec3(0.0f)) continue;
    ++reflecting;
    close += glm::all(glm::lessThanEqual(glm::abs(a - m), 1e-2f * a + 1e-6f));
  }
  EXPECT_GT(reflecting, 300);
  EXPECT_GE(double(close), 0.95 * double(reflecting));  // measured 97.8%; facet normals: 60%
  std::printf("mesh sphere reflector: %.2f%% of %d reflecting pixels within 1%% of the analytic sphere\n",
              100.0 * close / double(reflecting), reflecting);
  test::writeImagesOnFailure("mesh", mesh.image, analytic.image);
}

// Two parallel, emissive mirrors (mesh reflectors: thin boxes) facing each
// other across the camera. Every reflection keeps |cos| of the primary ray,
// so with bounces k a pixel is e * (1 + F + ... + F^k).
TEST(ReferenceMirror, BouncesBetweenParallelMirrorsFollowTheGeometricSeries) {
  const dvec3 base(0.8, 0.6, 0.4);
  const glm::vec3 emission(0.1f, 0.2f, 0.3f);
  scene::Scene scene;
  scene::Material mirror = test::mirrorMaterial(glm::vec3(base));
  mirror.emissive = emission;
  const glm::vec3 half(50.0f, 50.0f, 0.01f);
  test::addInstance(scene, test::makeBox(half), mirror, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, -2.0f}),
                    scene::ReflectorShape::Mesh);
  test::addInstance(scene, test::makeBox(half), mirror, glm::translate(glm::mat4(1.0f), {0.0f, 0.0f, 2.0f}),
                    scene::ReflectorShape::Mesh);
  const scene::Camera camera = test::lookAt({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 50.0f);

  std::vector<image::ImageRGBA> images;
  for (int bounces = 0; bounces <= 3; ++bounces) {
    ReferenceOptions options = smallOptions(64, 48);
    options.bounces = bounces;
    images.push_back(renderReference(scene, camera, options).image);
  }
  for (int bounces = 0; bounces <= 3; ++bounces) {
    image::ImageRGBA expected(64, 48);
    test::PixelChecks checks;
    for (uint32_t y = 0; y < 48; ++y) {
      for (uint32_t x = 0; x < 64; ++x) {
        const scene::Ray ray = scene::primaryRay(camera, 64, 48, x + 0.5f, y + 0.5f);
        const dvec3 reflectance = metalReflectance(base, std::abs(double(ray.direction.z)));
        dvec3 series(0.0), term(1.0);
        for (int k = 0; k <= bounces; ++k, term *= reflectance) series += term;
        const dvec3 want = dvec3(emission) * series;
        expected.at(x, y) = glm::vec4(glm::vec3(want), 1.0f);
        const glm::vec4 actual = images[bounces].at(x, y);
        checks.expectNear(x, y, actual, want, 1e-5, 0.0);
        if (bounces > 0) checks.expectTrue(actual.r > images[bounces - 1].at(x, y).r, x, y, "not brighter");
      }
    }
    EXPECT_EQ(checks.mismatches(), 0) << "bounces " << bounces;
    test::writeImagesOnFailure("bounces" + std::to_string(bounces), images[bounces], expected);
  }
}

TEST(ReferenceMirror, AnalyticEllipsoidCoversThePixelsOfItsEquation) {
  const glm::vec3 radii(1.5f, 0.7f, 1.0f);
  const glm::vec3 center(0.2f, -0.1f, 0.0f);
  const glm::mat4 transform = glm::scale(
      glm::rotate(glm::translate(glm::mat4(1.0f), center), glm::radians(30.0f), glm::vec3(0, 1, 0)), radii);
  scene::Scene scene;
  const uint32_t ellipsoid = test::addInstance(scene, test::makeOctahedron(1.0f),
                                               test::mirrorMaterial({1, 1, 1}), transform,
                                               scene::ReflectorShape::Ellipsoid);
  const scene::Camera camera = test::lookAt({1.0f, 2.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, 40.0f);
  ReferenceOptions options = smallOptions(72, 64);
  options.instanceIds = true;
  const ReferenceResult result = renderReference(scene, camera, options);

  const glm::dmat4 toUnitSphere = glm::inverse(glm::dmat4(transform));
  test::PixelChecks checks;
  int inside = 0, outside = 0;
  for (uint32_t y = 0; y < options.height; ++y) {
    for (uint32_t x = 0; x < options.width; ++x) {
      const scene::Ray ray = scene::primaryRay(camera, options.width, options.height, x + 0.5f, y + 0.5f);
      const dvec3 o = dvec3(toUnitSphere * glm::dvec4(dvec3(ray.origin), 1.0));
      const dvec3 d = dvec3(toUnitSphere * glm::dvec4(dvec3(ray.direction), 0.0));
      const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
      const double discriminant = (b * b - a * c) / (a * a);
      if (std::abs(discriminant) < 1e-2) continue;
      const uint32_t id = result.instanceIds[size_t(y) * options.width + x];
      if (discriminant > 0.0) {
        ++inside;
        checks.expectTrue(id == ellipsoid + 1 && result.image.at(x, y).a == 1.0f, x, y, "ellipsoid missed");
      } else {
        ++outside;
        checks.expectTrue(id == 0 && result.image.at(x, y) == glm::vec4(0.0f), x, y,
                          "hit outside the ellipsoid");
      }
    }
  }
  EXPECT_EQ(checks.mismatches(), 0);
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 500);
}

}  // namespace
}  // namespace spec::reference

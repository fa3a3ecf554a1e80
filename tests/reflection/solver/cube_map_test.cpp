// The reflector cube map: Vulkan's face layout, seamless bilinear sampling,
// the builders (analytic, surface of revolution, Embree mesh with its
// star-shape check), and the solver's accuracy on a cube-mapped ellipsoid,
// including reflections at the cube's poles, seams and corners.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "reflection/solver/reflector_cube_map.h"
#include "tests/reflection/solver/vertex_clouds.h"

namespace spec::testing {
namespace {

using reflection::ReflectorCubeMap;

std::shared_ptr<ReflectorCubeMap> ellipsoidCube(uint32_t faceSize) {
  const reflection::Ellipsoid e = tiltedEllipsoid();
  return std::make_shared<ReflectorCubeMap>(
      reflection::buildCubeMap(reflection::analyticReflector(e, e.center), faceSize));
}

// A UV sphere of radius `radius` around `centre`, as one scene instance.
scene::Scene uvSphereScene(const std::vector<std::pair<glm::vec3, float>>& spheres) {
  scene::Scene s;
  scene::Mesh mesh;
  const int rings = 64, segments = 128;
  for (const auto& [centre, radius] : spheres) {
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (int i = 0; i <= rings; ++i) {
      for (int j = 0; j <= segments; ++j) {
        const float theta = float(M_PI) * float(i) / float(rings), phi = 2.0f * float(M_PI) * float(j) / float(segments);
        const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
        mesh.vertices.push_back({centre + radius * n, n, glm::vec2(0.0f)});
      }
    }
    for (int i = 0; i < rings; ++i) {
      for (int j = 0; j < segments; ++j) {
        const uint32_t a = base + i * (segments + 1) + j, b = a + segments + 1;
        mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
    }
  }
  s.meshes.push_back(mesh);
  scene::Instance instance;
  instance.name = "ball";
  s.instances.push_back(instance);
  return s;
}

TEST(ReflectorCubeMap, SamplesAtTexelCentresReturnTheTexels) {
  const auto cube = ellipsoidCube(16);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < 16; y += 5) {
      for (uint32_t x = 0; x < 16; x += 3) {
        const glm::vec3 d = reflection::cubeFaceDirection(face, (x + 0.5f) / 16.0f, (y + 0.5f) / 16.0f);
        const glm::vec4 sampled = reflection::sampleCubeMap(*cube, d);
        const glm::vec4 texel = cube->texel(face, x, y);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(sampled[c], texel[c], 1e-5f) << face << " " << x << " " << y;
      }
    }
  }
}

TEST(ReflectorCubeMap, SamplingIsContinuousAcrossSeamsAndCorners) {
  const auto cube = ellipsoidCube(32);
  // Directions a hair apart on either side of an edge or at a corner. Along an
  // edge the taps beyond the face are the neighbour's own texels; at a corner
  // Vulkan averages three texels where this sampler takes one, hence the
  // looser bound there (measured 2.8e-3 in r for 32^2 faces).
  struct Seam {
    glm::vec3 direction;
    float radiusTolerance;
  };
  const Seam seams[] = {{{1.0f, 1.0f, 0.3f}, 1e-3f}, {{1.0f, -1.0f, -0.6f}, 1e-3f}, {{0.2f, 1.0f, -1.0f}, 1e-3f},
                        {{-1.0f, 0.5f, 1.0f}, 1e-3f}, {{1.0f, 1.0f, 1.0f}, 5e-3f},  {{-1.0f, -1.0f, 1.0f}, 5e-3f}};
  for (const Seam& seam : seams) {
    for (const glm::vec3& nudge : {glm::vec3(1e-4f, 0, 0), glm::vec3(0, 1e-4f, 0), glm::vec3(0, 0, 1e-4f)}) {
      const glm::vec4 a = reflection::sampleCubeMap(*cube, seam.direction + nudge);
      const glm::vec4 b = reflection::sampleCubeMap(*cube, seam.direction - nudge);
      EXPECT_LT(std::abs(a.x - b.x), seam.radiusTolerance)
          << seam.direction.x << " " << seam.direction.y << " " << seam.direction.z;
      EXPECT_LT(glm::length(glm::vec3(a.y, a.z, a.w) - glm::vec3(b.y, b.z, b.w)), 20.0f * seam.radiusTolerance);
    }
  }
}

TEST(ReflectorCubeMap, SolverOnCubeMappedEllipsoidIncludingSeamsAndPoles) {
  const reflection::Ellipsoid e = tiltedEllipsoid();
  const auto model = reflection::cubeMapReflector(ellipsoidCube(256));
  const ExactSolver exact = [e](const glm::dvec3& v) {
    return reflection::exactEllipsoidReflection(e, glm::dvec3(measurementCamera().eye), v);
  };
  const auto cloud = shellCloud(e, 20000, 1.05f, 3.0f, 43);
  const AccuracyReport all = compareWithExact(cloud, solveCloud(model, cloud, reflection::SolverKind::Robust), exact);
  std::printf("%s\n", all.summary("robust, ellipsoid cube map 256^2").c_str());
  EXPECT_LT(all.shareOverOnePixel(), 1e-3);
  EXPECT_LT(all.p99ErrorPx, 0.05);

  // Vertices whose exact reflection, seen from O, lies within 2 degrees of a
  // cube edge (two equal largest components) or a pole of a face.
  std::vector<glm::vec4> seams;
  for (const glm::vec4& v : shellCloud(e, 200000, 1.05f, 3.0f, 47)) {
    const reflection::ExactReflection t = exact(glm::dvec3(glm::vec3(v)));
    if (!t.visible) continue;
    const glm::dvec3 a = glm::abs(glm::normalize(t.point - glm::dvec3(e.center)));
    const double largest = std::max({a.x, a.y, a.z});
    const double second = a.x + a.y + a.z - largest - std::min({a.x, a.y, a.z});
    const bool nearEdge = largest - second < 0.035;
    const bool nearPole = largest > 0.9994;
    if (nearEdge || nearPole) seams.push_back(v);
  }
  ASSERT_GT(seams.size(), 500u);
  const AccuracyReport edges = compareWithExact(seams, solveCloud(model, seams, reflection::SolverKind::Robust), exact);
  std::printf("%s\n", edges.summary("robust, cube seams and poles").c_str());
  EXPECT_LT(edges.shareOverOnePixel(), 1e-3);
}

TEST(ReflectorCubeMap, RevolutionProfileMatchesItsFormula) {
  reflection::RevolutionProfile kettle;
  kettle.coefficients = glm::vec4(1.0f, 0.1f, -0.3f, 0.0f);  // r(c) = 1 + 0.1 c - 0.3 c^2
  const ReflectorCubeMap cube = reflection::buildCubeMap(kettle, glm::vec3(0.0f), 32);
  const glm::vec3 d = glm::normalize(reflection::cubeFaceDirection(4, 7.5f / 32.0f, 20.5f / 32.0f));
  const glm::vec4 t = cube.texel(4, 7, 20);
  const float c = d.y;
  EXPECT_NEAR(t.x, 1.0f + 0.1f * c - 0.3f * c * c, 1e-5f);
  const glm::vec3 gradient = (0.1f - 0.6f * c) * (glm::vec3(0, 1, 0) - c * d);
  EXPECT_NEAR(glm::length(glm::vec3(t.y, t.z, t.w) - gradient), 0.0f, 1e-5f);
  kettle.coefficients = glm::vec4(0.1f, 0.0f, -1.0f, 0.0f);  // negative near the poles
  EXPECT_THROW(reflection::buildCubeMap(kettle, glm::vec3(0.0f), 8), spec::Error);
}

TEST(ReflectorCubeMap, MeshCubeMapOfASphereMatchesTheSphere) {
  const ReflectorCubeMap cube = reflection::buildCubeMapFromMesh(uvSphereScene({{glm::vec3(0.0f), 1.0f}}), 0,
                                                                 glm::vec3(0.0f), 32);
  float worstRadius = 0.0f, worstGradient = 0.0f;
  for (size_t i = 0; i < cube.texels.size(); i += 4) {
    worstRadius = std::max(worstRadius, std::abs(cube.texels[i] - 1.0f));
    worstGradient = std::max(worstGradient, glm::length(glm::vec3(cube.texels[i + 1], cube.texels[i + 2], cube.texels[i + 3])));
  }
  EXPECT_LT(worstRadius, 2e-3f);   // chord error of a 64 x 128 tessellation
  EXPECT_LT(worstGradient, 5e-3f);  // from the smooth vertex normals
}

TEST(ReflectorCubeMap, MeshThatIsNotStarShapedIsRefusedNamingTheDirection) {
  // Two disjoint balls: rays from O between them meet the surface twice.
  const scene::Scene twoBalls = uvSphereScene({{glm::vec3(-0.6f, 0, 0), 0.7f}, {glm::vec3(1.5f, 0, 0), 0.5f}});
  try {
    reflection::buildCubeMapFromMesh(twoBalls, 0, glm::vec3(-0.6f, 0.0f, 0.0f), 16);
    FAIL() << "a mesh that is not star-shaped was accepted";
  } catch (const spec::Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("ball: not star-shaped around O"), std::string::npos) << message;
    EXPECT_NE(message.find("towards ("), std::string::npos) << message;
  }
  // O outside the ball: some rays miss.
  EXPECT_THROW(reflection::buildCubeMapFromMesh(uvSphereScene({{glm::vec3(0.0f), 1.0f}}), 0, glm::vec3(3.0f, 0, 0), 8),
               spec::Error);
}

}  // namespace
}  // namespace spec::testing

// SPECULAR_SKIP_PATCH_UNREACHABLE (reflection/api/patch_reach.h): a later
// patch of a split reflector solves only the instances some piece of it can
// reflect to the eye. The test is conservative: every exact reflection, on a
// random piece or on a point of the teapot's patches, passes it; it culls
// what lies behind a flat patch's mirror directions and a patch that faces
// away; and the built-in scene with every reflection renders the same
// picture with the rule on and off while solving fewer vertices with it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "engine/image/compare.h"
#include "engine/scene/builtin_scene.h"
#include "engine/scene/procedural.h"
#include "reflection/api/patch_reach.h"
#include "reflection/api/reflector_patches.h"
#include "samples/host/reflection_frame.h"
#include "tests/api/patch_split_support.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

using reflection::api::PatchPiece;
using reflection::api::PatchSplit;
using reflection::api::pieceMayFaceEye;
using reflection::api::pieceMayReflect;

constexpr float kPi = 3.14159265f;

glm::vec3 randomUnit(std::mt19937& random) {
  std::normal_distribution<float> normal;
  for (;;) {
    const glm::vec3 v(normal(random), normal(random), normal(random));
    if (glm::length(v) > 1e-3f) return glm::normalize(v);
  }
}

// A unit vector within `angle` of `axis`.
glm::vec3 within(std::mt19937& random, const glm::vec3& axis, float angle) {
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const float cosine = 1.0f - uniform(random) * (1.0f - std::cos(angle));
  glm::vec3 side = glm::cross(axis, randomUnit(random));
  while (glm::length(side) < 1e-3f) side = glm::cross(axis, randomUnit(random));
  side = glm::normalize(side);
  return cosine * axis + std::sqrt(std::max(0.0f, 1.0f - cosine * cosine)) * side;
}

// An exact reflection at P about n seen from E (n facing E): a ball holding
// a point V on the reflected ray, V somewhere inside it.
glm::vec4 ballOnReflectedRay(std::mt19937& random, const glm::vec3& p, const glm::vec3& n, const glm::vec3& eye) {
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const glm::vec3 v = p + (0.05f + 5.0f * uniform(random)) * glm::reflect(glm::normalize(p - eye), n);
  const float radius = 0.01f + 0.5f * uniform(random);
  return glm::vec4(v + radius * uniform(random) * randomUnit(random), radius);
}

TEST(PatchReach, EveryExactReflectionOnARandomPiecePassesTheTest) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  int tried = 0, culledElsewhere = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    PatchPiece piece;
    piece.center = 2.0f * randomUnit(random);
    piece.radius = 0.02f + 0.5f * uniform(random);
    piece.axis = randomUnit(random);
    piece.halfAngle = 0.6f * uniform(random) * uniform(random);
    const glm::vec3 p = piece.center + piece.radius * uniform(random) * randomUnit(random);
    const glm::vec3 n = within(random, piece.axis, piece.halfAngle);
    const glm::vec3 eye = p + (0.1f + 6.0f * uniform(random)) * within(random, n, 0.5f * kPi - 1e-3f);
    ++tried;
    EXPECT_TRUE(pieceMayFaceEye(piece, eye)) << "trial " << trial;
    const glm::vec4 ball = ballOnReflectedRay(random, p, n, eye);
    EXPECT_TRUE(pieceMayReflect(piece, eye, ball)) << "trial " << trial;
    // The ball mirrored through the piece's centre is mostly out of reach.
    const glm::vec4 opposite(2.0f * piece.center - glm::vec3(ball), ball.w);
    culledElsewhere += !pieceMayReflect(piece, eye, opposite);
  }
  std::printf("%d exact reflections kept; %d of their balls mirrored through the piece culled\n", tried,
              culledElsewhere);
  // The test is not vacuous: it culls a good share of what it cannot reach.
  EXPECT_GT(culledElsewhere, tried / 4);
}

struct SplitTeapot {
  scene::Mesh body;
  std::vector<float> positions;
  PatchSplit split;
};

SplitTeapot splitTeapot() {
  SplitTeapot t{scene::makeTeapot(12).body, {}, {}};
  const glm::vec3 origin = scene::teapotBodyCenter();
  MeshSplit s = splitMesh(t.body, origin);
  t.positions = std::move(s.positions);
  t.split = std::move(s.split);
  const uint32_t n = uint32_t(t.body.vertices.size()), count = uint32_t(t.body.indices.size());
  t.split.pieces =
      reflection::api::patchPieces(t.positions.data(), n, t.body.indices.data(), count, t.split, origin, 256);
  return t;
}

bool patchMayReflect(const std::vector<PatchPiece>& pieces, const glm::vec3& eye, const glm::vec4& ball) {
  return std::any_of(pieces.begin(), pieces.end(),
                     [&](const PatchPiece& piece) { return pieceMayReflect(piece, eye, ball); });
}

TEST(PatchReach, EveryExactReflectionOnTheTeapotsPatchesPassesTheTest) {
  const SplitTeapot t = splitTeapot();
  ASSERT_GE(t.split.count, 4u);
  ASSERT_EQ(t.split.pieces.size(), t.split.count);
  EXPECT_TRUE(t.split.pieces[0].empty());
  const uint32_t vertices = uint32_t(t.body.vertices.size());
  const std::vector<glm::vec3> normals = reflection::api::areaWeightedNormals(
      t.positions.data(), vertices, t.body.indices.data(), uint32_t(t.body.indices.size()));
  std::mt19937 random(11);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (uint32_t k = 1; k < t.split.count; ++k) {
    const std::vector<PatchPiece>& pieces = t.split.pieces[k];
    ASSERT_FALSE(pieces.empty());
    for (int trial = 0; trial < 3000; ++trial) {
      // A point of one of the patch's triangles, the normal interpolated there.
      const uint32_t j = uint32_t(uniform(random) * float(t.split.triangleCount[k])) % t.split.triangleCount[k];
      const uint32_t* i = t.body.indices.data() + 3 * t.split.order[t.split.firstTriangle[k] + j];
      float a = uniform(random), b = uniform(random);
      if (a + b > 1.0f) a = 1.0f - a, b = 1.0f - b;
      const glm::vec3 w(1.0f - a - b, a, b);
      glm::vec3 p(0.0f), n(0.0f);
      for (int c = 0; c < 3; ++c) {
        p += w[c] * t.body.vertices[i[c]].position;
        n += w[c] * normals[i[c]];
      }
      n = glm::normalize(n);
      const glm::vec3 eye = p + (0.5f + 10.0f * uniform(random)) * within(random, n, 0.5f * kPi - 1e-3f);
      EXPECT_TRUE(std::any_of(pieces.begin(), pieces.end(),
                              [&](const PatchPiece& piece) { return pieceMayFaceEye(piece, eye); }))
          << "patch " << k << " trial " << trial;
      EXPECT_TRUE(patchMayReflect(pieces, eye, ballOnReflectedRay(random, p, n, eye)))
          << "patch " << k << " trial " << trial;
    }
  }
}

// The teapot's flat lid top (under the knob: y 2.7, radius 0.2, Newell's
// units), seen from above: what lies far below the lid cannot be reflected
// in it, what lies above can; from far below it faces away.
TEST(PatchReach, TheFlatLidTopCullsWhatLiesBelowItAndFacesAwayFromBelow) {
  const SplitTeapot t = splitTeapot();
  uint32_t top = 0;
  for (uint32_t k = 1; k < t.split.count; ++k)
    if (t.split.lower[k].y > 2.69f && t.split.upper[k].x > 0.15f) top = k;
  ASSERT_NE(top, 0u) << "no flat lid top among the patches";
  const std::vector<PatchPiece>& pieces = t.split.pieces[top];
  const glm::vec3 eye(2.0f, 8.0f, 3.0f);
  EXPECT_FALSE(patchMayReflect(pieces, eye, glm::vec4(0.0f, -6.0f, 0.0f, 1.0f)));
  EXPECT_FALSE(patchMayReflect(pieces, eye, glm::vec4(3.0f, 0.0f, 4.0f, 0.5f)));
  EXPECT_TRUE(patchMayReflect(pieces, eye, glm::vec4(-2.0f, 8.0f, -3.0f, 0.5f)));  // the mirror direction
  EXPECT_TRUE(patchMayReflect(pieces, eye, glm::vec4(0.0f, 2.7f, 0.0f, 0.1f)));    // touching it
  EXPECT_TRUE(patchMayReflect(pieces, eye, glm::vec4(0.0f, -6.0f, 0.0f, 0.0f)));   // no bounds: kept
  EXPECT_TRUE(std::none_of(pieces.begin(), pieces.end(), [](const PatchPiece& piece) {
    return pieceMayFaceEye(piece, glm::vec3(0.5f, -20.0f, 0.0f));
  }));
}

class ApiPatchCullingTest : public spec::testing::GpuTest {
 protected:
  struct Run {
    reflection::ReflectionFrame frame;
    SpecularFrameStats stats{};
  };

  Run render(const scene::Scene& scene, const scene::Camera& camera, uint32_t disabledRules) {
    reflection::ReflectionRenderOptions options;
    options.width = options.height = 192;
    options.severalReflections = true;
    options.keepSolverResults = false;
    options.disabledSkipRules = disabledRules;
    reflection::ReflectionRenderer r = reflection::createReflectionRenderer(ctx(), commandPool(), scene, options);
    Run run;
    run.frame = reflection::renderReflectionFrame(ctx(), commandPool(), r, camera);
    run.stats = r.exact.lastStats;
    reflection::destroyReflectionRenderer(device(), r);
    return run;
  }
};

// The built-in camera at 15 degrees (the teapot at the pixel size of its 40
// degrees at 512 px), and from above, where the lid's patches face the eye.
TEST_F(ApiPatchCullingTest, TheBuiltInSceneLooksTheSameAndSolvesFewerVertices) {
  const scene::Scene builtin = scene::makeBuiltinScene();
  scene::Camera front = builtin.cameras.front();
  front.yfovDegrees = 15.0f;
  scene::Camera above = front;
  above.eye = front.target + glm::vec3(0.3f, 1.6f, 0.9f);
  for (const scene::Camera& camera : {front, above}) {
    const Run on = render(builtin, camera, 0);
    const Run off = render(builtin, camera, SPECULAR_SKIP_PATCH_UNREACHABLE);
    const image::CompareResult diff = image::compareImages(on.frame.image, off.frame.image);
    std::printf("rule on: %u vertices solved, off: %u; on vs off: mean %.2g, max %.3g, %llu px over 2/255\n",
                on.stats.solvedVertices, off.stats.solvedVertices, diff.meanAbsError, diff.maxError,
                static_cast<unsigned long long>(diff.pixelsOverThreshold));
    // Reflected triangles that overlap at one depth draw in the order of the
    // passes' atomics, so two runs may differ where they do (the lid's
    // patches overlap at their creases): measured on lavapipe between two
    // runs of one plan, 0 to 17 pixels over 2/255 from the front and 37 to
    // 64 from above, mean 0.00058, the worst pixel 0.82 off.
    EXPECT_LE(diff.pixelsOverThreshold, 150u);
    EXPECT_LT(diff.meanAbsError, 2e-3);
    // Measured: 14% and 17% fewer (the patches' solves over the instances
    // they can show, patch 0's over all).
    EXPECT_LT(double(on.stats.solvedVertices), 0.95 * double(off.stats.solvedVertices));
  }
}

}  // namespace
}  // namespace spec::api_test

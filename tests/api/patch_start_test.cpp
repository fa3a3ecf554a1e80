// The start of a vertex's solve on a patch of a split reflector
// (shaders/shared/patch_start.h): host_patches.comp lets a vertex score only
// the candidates that patchCandidateMayStart keeps for the ball round its
// cell of 8 vertices. The test is conservative (no vertex of a ball scores
// the skip score at a candidate it leaves out), so the cell's search finds
// the full search's start and skips the same vertices: checked on every
// vertex of the built-in scene against the teapot's patches, with the eye
// of each of its cameras and random ones, in C++ with the shader's functions.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "engine/scene/builtin_scene.h"
#include "reflection/api/reflector_patches.h"
#include "shared/patch_start.h"
#include "tests/api/patch_split_support.h"

namespace spec::api_test {
namespace {

using gpu_shared::patchCandidateMayStart;
using gpu_shared::patchStartScore;
using reflection::api::kPatchCandidates;
using reflection::api::PatchSplit;

constexpr uint32_t kCellSize = 8;  // host_patches.comp

glm::vec3 randomUnit(std::mt19937& random) {
  std::normal_distribution<float> normal;
  for (;;) {
    const glm::vec3 v(normal(random), normal(random), normal(random));
    if (glm::length(v) > 1e-3f) return glm::normalize(v);
  }
}

// A candidate of a patch as the shader holds it for one eye.
struct Candidate {
  glm::vec3 p, n, toE, mirror;
  bool facesEye;
};

std::vector<Candidate> patchCandidates(const PatchSplit& split, uint32_t k, const glm::vec3& eye) {
  std::vector<Candidate> out;
  for (uint32_t j = 0; j < kPatchCandidates; ++j) {
    Candidate c;
    c.p = glm::vec3(split.candidates[2 * (k * kPatchCandidates + j)]);
    c.n = glm::vec3(split.candidates[2 * (k * kPatchCandidates + j) + 1]);
    c.toE = glm::normalize(eye - c.p);
    c.mirror = gpu_shared::patchMirror(c.n, c.toE);
    c.facesEye = glm::dot(c.n, c.toE) > 0.0f;
    out.push_back(c);
  }
  return out;
}

// The best candidate for v among those `kept` selects (its index), or -1
// where none reaches the skip score: host_patches.comp's startFromCandidates.
int bestStart(const std::vector<Candidate>& candidates, const std::vector<uint8_t>& kept, const glm::vec3& v) {
  float best = -2.0f;
  int start = -1;
  for (uint32_t c = 0; c < candidates.size(); ++c) {
    if (!kept[c] || !candidates[c].facesEye) continue;
    const float score = patchStartScore(candidates[c].p, candidates[c].n, candidates[c].toE, v);
    if (score > best) {
      best = score;
      start = int(c);
    }
  }
  return best < SPEC_PATCH_SKIP_BELOW ? -1 : start;
}

// The ball round `points` as host_patches.comp's cellBall makes it.
glm::vec4 cellBall(const glm::vec3* points, size_t count) {
  glm::vec3 lower(3.0e38f), upper(-3.0e38f);
  for (size_t j = 0; j < count; ++j) {
    lower = glm::min(lower, points[j]);
    upper = glm::max(upper, points[j]);
  }
  return glm::vec4(0.5f * (lower + upper), 0.5f * glm::length(upper - lower));
}

struct BuiltinTeapot {
  PatchSplit split;
  glm::mat4 worldToBody{1.0f};
  std::vector<std::vector<glm::vec3>> others;  // per other instance, its vertices in the body's space
  std::vector<glm::vec3> eyes;                 // the scene's cameras, in the body's space
};

BuiltinTeapot builtinTeapot() {
  const scene::Scene s = scene::makeBuiltinScene();
  BuiltinTeapot t;
  const auto body = std::find_if(s.instances.begin(), s.instances.end(),
                                 [](const scene::Instance& i) { return i.reflector.has_value(); });
  EXPECT_NE(body, s.instances.end());
  if (body == s.instances.end()) return t;
  t.worldToBody = glm::inverse(body->transform);
  const glm::vec3 origin(t.worldToBody * glm::vec4(body->reflector->center.value(), 1.0f));
  t.split = splitMesh(s.meshes[body->mesh], origin).split;
  for (const scene::Instance& instance : s.instances) {
    if (&instance == &*body) continue;
    std::vector<glm::vec3> vertices;
    const glm::mat4 toBody = t.worldToBody * instance.transform;
    for (const scene::Vertex& v : s.meshes[instance.mesh].vertices)
      vertices.push_back(glm::vec3(toBody * glm::vec4(v.position, 1.0f)));
    t.others.push_back(std::move(vertices));
  }
  for (const scene::Camera& camera : s.cameras)
    t.eyes.push_back(glm::vec3(t.worldToBody * glm::vec4(camera.eye, 1.0f)));
  return t;
}

TEST(PatchStart, TheMirrorReachCoversTwiceTheSkipAngle) {
  const float skipAngle = std::acos(SPEC_PATCH_SKIP_BELOW);
  const float reach = std::atan2(SPEC_PATCH_MIRROR_REACH_SIN, SPEC_PATCH_MIRROR_REACH_COS);
  EXPECT_NEAR(glm::length(glm::vec2(SPEC_PATCH_MIRROR_REACH_COS, SPEC_PATCH_MIRROR_REACH_SIN)), 1.0f, 1e-6f);
  EXPECT_GE(reach, 2.0f * skipAngle + 0.017f);  // a degree or more to spare
}

// Every vertex of the built-in scene, in cells of 8 consecutive vertices of
// an instance (as the world vertex ranges hold them), against every patch
// of the teapot (patch 0's second start searches its candidates too).
TEST(PatchStart, TheCellSearchFindsTheFullSearchsStartOnTheBuiltInScene) {
  BuiltinTeapot t = builtinTeapot();
  ASSERT_GE(t.split.count, 4u);
  std::mt19937 random(5);
  for (int e = 0; e < 3; ++e) t.eyes.push_back(glm::vec3(0.0f, 1.5f, 0.0f) + 12.0f * randomUnit(random));
  uint64_t scored = 0, kept = 0, starts = 0, skips = 0, mismatches = 0;
  for (const glm::vec3& eye : t.eyes) {
    for (uint32_t k = 0; k < t.split.count; ++k) {
      const std::vector<Candidate> candidates = patchCandidates(t.split, k, eye);
      const std::vector<uint8_t> all(candidates.size(), 1);
      for (const std::vector<glm::vec3>& vertices : t.others) {
        for (size_t first = 0; first < vertices.size(); first += kCellSize) {
          const size_t count = std::min<size_t>(kCellSize, vertices.size() - first);
          const glm::vec4 ball = cellBall(&vertices[first], count);
          std::vector<uint8_t> cell(candidates.size(), 0);
          for (uint32_t c = 0; c < candidates.size(); ++c)
            cell[c] = candidates[c].facesEye && patchCandidateMayStart(candidates[c].p, candidates[c].n,
                                                                       candidates[c].mirror, ball);
          const uint32_t cellKept = uint32_t(std::count(cell.begin(), cell.end(), 1));
          for (size_t j = first; j < first + count; ++j) {
            const int full = bestStart(candidates, all, vertices[j]);
            const int fromCell = bestStart(candidates, cell, vertices[j]);
            mismatches += full != fromCell;
            EXPECT_EQ(full, fromCell) << "patch " << k << " vertex " << j;
            ++(full < 0 ? skips : starts);
            scored += candidates.size();
            kept += cellKept;
          }
        }
      }
    }
  }
  std::printf("%llu starts, %llu skips, %llu mismatches; the cells score %.1f%% of the candidates\n",
              (unsigned long long)starts, (unsigned long long)skips, (unsigned long long)mismatches,
              100.0 * double(kept) / double(scored));
  EXPECT_GT(starts, 1000u);  // not vacuous: many vertices do start on a patch
  EXPECT_LT(kept, scored / 4);  // and the cells leave out most candidates
}

// Random balls near and far (touching the candidate, grazing its tangent
// plane), random vertices inside: none that reaches the skip score at a
// candidate is in a ball the test leaves the candidate out for.
TEST(PatchStart, NoVertexOfABallTheTestLeavesOutReachesTheSkipScore) {
  std::mt19937 random(9);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  int culled = 0, reached = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const glm::vec3 p = randomUnit(random), n = randomUnit(random);
    const glm::vec3 eye = p + (0.1f + 10.0f * uniform(random)) * randomUnit(random);
    const glm::vec3 toE = glm::normalize(eye - p);
    if (glm::dot(n, toE) <= 0.0f) continue;
    // Near the mirror direction half the time, so that the reach's border is tried.
    const glm::vec3 mirror = glm::reflect(-toE, n);
    const glm::vec3 way = uniform(random) < 0.5f ? glm::normalize(mirror + 1.5f * uniform(random) * randomUnit(random))
                                                 : randomUnit(random);
    const float distance = 0.001f + 5.0f * uniform(random) * uniform(random);
    const float radius = distance * uniform(random) * uniform(random);
    const glm::vec4 ball(p + distance * way, radius);
    if (patchCandidateMayStart(p, n, gpu_shared::patchMirror(n, toE), ball)) continue;
    ++culled;
    for (int j = 0; j < 16; ++j) {
      const glm::vec3 v = glm::vec3(ball) + ball.w * std::cbrt(uniform(random)) * randomUnit(random);
      const bool reaches = patchStartScore(p, n, toE, v) >= SPEC_PATCH_SKIP_BELOW;
      reached += reaches;
      EXPECT_FALSE(reaches) << "trial " << trial;
    }
  }
  std::printf("%d balls culled, %d of their vertices reach the skip score\n", culled, reached);
  EXPECT_GT(culled, 10000);
}

}  // namespace
}  // namespace spec::api_test

// Stability of the reflections over a slow camera move along the demo's path
// (the scene frozen at frame 100, the camera of frames 100..111): from one
// frame to the next, no converged vertex's reflection jumps on screen by more
// than a bound derived from the camera's own motion, and no vertex flips
// between converged and another status and back where the reference says its
// reflection is there all along. The exact method is asserted on all three
// reflectors; the environment map's and the reference's figures (on the
// chrome sphere, where both have closed forms) are printed beside it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "engine/scene/camera.h"
#include "reflection/shape/reflector_surface.h"
#include "reflection/solver/ground_truth.h"
#include "reflection/solver/reflector_cube_map.h"
#include "reflection/solver/reflector_model.h"
#include "samples/demo/demo_renderer.h"
#include "samples/host/reflection_frame.h"
#include "samples/host/reflector_setup.h"
#include "tests/demo/demo_test_options.h"
#include "tests/demo/stationary_points.h"
#include "tests/support/gpu_test.h"

namespace spec::demo {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 90;
constexpr uint32_t kPoseFrame = 100, kCameraFrames = 12;

// How far the camera's own motion moves what lies around a reflector on
// screen: the largest reprojection shift of its world bounds' corners and
// centre between two cameras.
float cameraShift(const scene::Camera& a, const scene::Camera& b, glm::vec3 lo, glm::vec3 hi) {
  float shift = 0.0f;
  for (int corner = 0; corner < 9; ++corner) {
    const glm::vec3 p = corner == 8 ? 0.5f * (lo + hi)
                                    : glm::vec3(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    glm::vec2 pa, pb;
    if (scene::projectToPixel(a, kWidth, kHeight, p, pa) && scene::projectToPixel(b, kWidth, kHeight, p, pb))
      shift = std::max(shift, glm::distance(pa, pb));
  }
  return shift;
}

// One method's answers for one reflector over the camera move: per frame,
// per vertex, the reflection point and whether it counts as converged.
struct Track {
  std::vector<std::vector<glm::vec3>> points;
  std::vector<std::vector<bool>> converged;
};

struct Stability {
  double worstJumpPixels = 0.0;  // between consecutive frames, both converged
  double worstRatio = 0.0;       // jump over the camera's own shift
  double worstShift = 0.0;
  uint64_t jumps = 0;            // vertex steps compared
  uint64_t overBound = 0;
  uint64_t flips = 0;            // vertices converged, not, converged (or the reverse) in three frames
  uint64_t everConverged = 0;    // vertices converged in some frame
  struct Flip {
    size_t vertex;
    size_t frame;  // the first of the three
  };
  std::vector<Flip> flipped;  // the first flip of each vertex that flips
};

// The bound: the reflection may move twice as far as the camera's own motion
// moves the reflector's surroundings (a reflection slides over the surface as
// the eye moves, and a convex mirror's virtual images lie between its surface
// and its focus, so they move with the surface's parallax), plus the solver's
// tolerance of 0.25 px on each of the two frames.
double jumpBound(double shift) { return 2.0 * shift + 0.5; }

Stability measure(const Track& track, const std::vector<scene::Camera>& cameras, const std::vector<float>& shifts) {
  Stability s;
  const size_t frames = track.points.size();
  for (size_t f = 0; f + 1 < frames; ++f)
    for (size_t v = 0; v < track.points[f].size(); ++v) {
      if (!track.converged[f][v] || !track.converged[f + 1][v]) continue;
      glm::vec2 a, b;
      if (!scene::projectToPixel(cameras[f], kWidth, kHeight, track.points[f][v], a) ||
          !scene::projectToPixel(cameras[f + 1], kWidth, kHeight, track.points[f + 1][v], b))
        continue;
      const double jump = glm::distance(a, b);
      ++s.jumps;
      s.worstJumpPixels = std::max(s.worstJumpPixels, jump);
      s.worstShift = std::max(s.worstShift, double(shifts[f]));
      s.worstRatio = std::max(s.worstRatio, jump / std::max(double(shifts[f]), 1e-6));
      s.overBound += jump > jumpBound(shifts[f]);
    }
  for (size_t v = 0; frames > 0 && v < track.points[0].size(); ++v) {
    for (size_t f = 0; f < frames; ++f)
      if (track.converged[f][v]) {
        ++s.everConverged;
        break;
      }
    for (size_t f = 0; f + 2 < frames; ++f)
      if (track.converged[f][v] == track.converged[f + 2][v] && track.converged[f][v] != track.converged[f + 1][v]) {
        ++s.flips;
        s.flipped.push_back({v, f});
        break;
      }
  }
  return s;
}

void print(const char* method, const char* reflector, const Stability& s) {
  std::printf("%-7s %-14s worst jump %.2f px (camera's own shift up to %.2f px, worst jump/shift %.2f), %llu of "
              "%llu steps over the bound, %llu of %llu vertices flip status\n",
              method, reflector, s.worstJumpPixels, s.worstShift, s.worstRatio, (unsigned long long)s.overBound,
              (unsigned long long)s.jumps, (unsigned long long)s.flips, (unsigned long long)s.everConverged);
}

// A flip is the solver's fault where, in a frame it did not converge next to
// one where it did, the reference (stationaryPointsNear: a dense search of the
// same model of the reflector) has a reflection within the jump bound of the
// converged one, visible beyond the solver's accuracy. A reflection on the
// silhouette to within that accuracy (its facing cosine within the solver's
// visibility slack, the angle the tolerance of 0.25 px subtends at P) may be
// reported either way, and one that the reference does not have near there
// vanished for real.
struct DenseReference {
  reflection::ReflectorModel model;
  std::vector<gpu_shared::SolverParams> params;  // per camera
  std::vector<glm::vec3> vertices;               // world space, per vertex
};

// What the reference has within `bound` pixels of a converged answer (seen in
// camera `from`) at camera `at`.
enum class Nearby { Nothing, OnSilhouette, Visible };

Nearby referenceNear(const DenseReference& reference, const std::vector<scene::Camera>& cameras, size_t vertex,
                     size_t at, size_t from, const glm::vec3& convergedPoint, double bound) {
  glm::vec2 seen;
  if (!scene::projectToPixel(cameras[from], kWidth, kHeight, convergedPoint, seen)) return Nearby::Nothing;
  const gpu_shared::SolverParams& p = reference.params[at];
  // The search reaches twice the bound, as an angle at O.
  const glm::vec3 origin(p.origin);
  const float radians = float(2.0 * bound / p.eye.w) * glm::distance(glm::vec3(p.eye), convergedPoint) /
                        glm::distance(convergedPoint, origin);
  Nearby nearby = Nearby::Nothing;
  for (const StationaryPoint& s : stationaryPointsNear(p, reference.model.cubeMap.get(), reference.vertices[vertex],
                                                       convergedPoint, glm::clamp(radians, 1e-3f, 0.3f))) {
    glm::vec2 pixel;
    if (!s.onReflector || s.facingOverSlack < -1.0f ||
        !scene::projectToPixel(cameras[at], kWidth, kHeight, s.point, pixel) || glm::distance(pixel, seen) > bound)
      continue;
    if (s.facingOverSlack > 1.0f) return Nearby::Visible;
    nearby = Nearby::OnSilhouette;
  }
  return nearby;
}

struct FlipCauses {
  uint64_t missed = 0;        // the reference's reflection was there, visible: the solver's fault
  uint64_t onSilhouette = 0;  // within the solver's accuracy of the silhouette
  uint64_t vanished = 0;      // the reference has no reflection near there either
};

FlipCauses explainFlips(const Stability& s, const Track& track, const DenseReference& reference,
                        const std::vector<scene::Camera>& cameras, const std::vector<float>& shifts) {
  FlipCauses causes;
  for (const Stability::Flip& flip : s.flipped) {
    const size_t f = flip.frame, v = flip.vertex;
    // The frames that did not converge, each next to one that did.
    const bool middleFailed = track.converged[f][v];
    const size_t failed[2] = {middleFailed ? f + 1 : f, middleFailed ? f + 1 : f + 2};
    const size_t converged[2] = {middleFailed ? f : f + 1, middleFailed ? f + 2 : f + 1};
    Nearby worst = Nearby::Nothing;
    for (int k = 0; k < 2; ++k)
      worst = std::max(worst, referenceNear(reference, cameras, v, failed[k], converged[k],
                                            track.points[converged[k]][v], jumpBound(shifts[f + k])));
    ++(worst == Nearby::Visible ? causes.missed : worst == Nearby::OnSilhouette ? causes.onSilhouette : causes.vanished);
  }
  return causes;
}

// The exact method's answers over the camera move, per reflector, and the cameras.
std::vector<Track> trackCameraMove(DemoRenderer& renderer, size_t reflectors, std::vector<scene::Camera>& cameras) {
  std::vector<Track> tracks(reflectors);
  cameras.clear();
  for (uint32_t i = 0; i < kCameraFrames; ++i) {
    const DemoFrame frame = renderer.render(kPoseFrame, kPoseFrame + i);
    cameras.push_back(renderer.demo().scene.cameras.at(0));
    EXPECT_EQ(frame.solves.size(), reflectors);
    for (size_t r = 0; r < reflectors && r < frame.solves.size(); ++r) {
      EXPECT_TRUE(frame.solves[r].onScreen) << "reflector " << r << " at camera frame " << kPoseFrame + i;
      std::vector<glm::vec3>& points = tracks[r].points.emplace_back();
      std::vector<bool>& converged = tracks[r].converged.emplace_back();
      for (const gpu_shared::SolverResult& result : frame.solves[r].results) {
        points.push_back(glm::vec3(result.pointLength));
        converged.push_back(result.status == SPEC_SOLVER_CONVERGED);
      }
    }
  }
  return tracks;
}

class DemoStabilityTest : public testing::GpuTest {};

// With warm start, as the demo runs, and from the arc start every frame (so
// the warm start's fallback to the arc start hides no fault of the solver's,
// and the warm start loses nothing the arc start finds).
TEST_F(DemoStabilityTest, ReflectionsFollowTheCameraWithoutJumpsOrFlips) {
  DemoScene demo = makeDemoScene();
  poseDemoScene(demo, kPoseFrame);  // as the renderer poses it below
  const std::vector<reflection::ReflectorSetup> setups = demoReflectorSetups(demo);
  const char* names[] = {"kettle", "chrome sphere", "concave mirror"};
  ASSERT_EQ(setups.size(), std::size(names));
  // The reference sees each reflector as the solver does: the analytic ones
  // in closed form, the kettle through a cube map of the same size, traced on
  // the CPU from the same mesh through the same texel directions.
  std::vector<DenseReference> dense(setups.size());
  for (size_t r = 0; r < setups.size(); ++r) {
    dense[r].model = setups[r].model;
    if (dense[r].model.evaluation == reflection::ReflectorEvaluation::CubeMap)
      dense[r].model = reflection::cubeMapReflector(std::make_shared<const reflection::ReflectorCubeMap>(
          reflection::buildCubeMapFromMesh(demo.scene, setups[r].surface.instance, setups[r].surface.center,
                                           reflection::ReflectionRenderOptions{}.meshCubeFaceSize)));
    for (const scene::Instance& instance : demo.scene.instances)
      for (const scene::Vertex& vertex : demo.scene.meshes[instance.mesh].vertices)
        dense[r].vertices.push_back(glm::vec3(instance.transform * glm::vec4(vertex.position, 1.0f)));
  }

  std::vector<scene::Camera> cameras;
  std::vector<Track> warmTracks;
  for (const bool warmStart : {true, false}) {
    const DemoOptions options = demoTestOptions(kWidth, kHeight, warmStart, true);
    DemoRenderer renderer(&ctx(), commandPool(), options);
    const std::vector<Track> exact = trackCameraMove(renderer, setups.size(), cameras);
    ASSERT_EQ(cameras.size(), kCameraFrames);
    if (warmStart) warmTracks = exact;
    // The warm start never loses a reflection the arc start finds: a warm
    // solve that does not converge is solved again from the arc start.
    for (size_t r = 0; !warmStart && r < setups.size(); ++r) {
      uint64_t lost = 0;
      for (size_t f = 0; f < kCameraFrames; ++f)
        for (size_t v = 0; v < exact[r].converged[f].size(); ++v)
          lost += exact[r].converged[f][v] && !warmTracks[r].converged[f][v];
      EXPECT_EQ(lost, 0u) << names[r] << ": vertex frames converged from the arc start, not warm started";
    }
    const char* method = warmStart ? "exact" : "arc";
    for (size_t r = 0; r < setups.size(); ++r) {
      dense[r].params.clear();
      for (const scene::Camera& camera : cameras)
        dense[r].params.push_back(reflection::makeSolverParams(
            dense[r].model, reflection::solverView(camera, kWidth, kHeight), options.solver, 1));
      std::vector<float> shifts;
      for (size_t f = 0; f + 1 < cameras.size(); ++f)
        shifts.push_back(cameraShift(cameras[f], cameras[f + 1], setups[r].boundsMin, setups[r].boundsMax));
      const Stability s = measure(exact[r], cameras, shifts);
      const FlipCauses causes = explainFlips(s, exact[r], dense[r], cameras, shifts);
      print(method, names[r], s);
      std::printf("        %-14s flips: %llu with the reference's reflection visible there all along, %llu on the "
                  "silhouette within the tolerance, %llu where the reference's vanishes too\n",
                  names[r], (unsigned long long)causes.missed, (unsigned long long)causes.onSilhouette,
                  (unsigned long long)causes.vanished);
      EXPECT_GT(s.jumps, 10000u) << method << " " << names[r];
      EXPECT_EQ(s.overBound, 0u) << method << " " << names[r] << ": worst jump " << s.worstJumpPixels << " px";
      EXPECT_EQ(causes.missed, 0u) << method << " " << names[r] << ": " << s.flips << " vertices flip status";
    }
  }

  // The chrome sphere by the reference (the exact reflection point, double
  // precision) and by the environment map (the point whose mirror direction
  // is V - O, as if V were infinitely far): the same figures, printed.
  const reflection::Ellipsoid& sphere = setups[1].surface.ellipsoid;
  Track reference, envmap;
  for (const scene::Camera& camera : cameras) {
    std::vector<glm::vec3>& refPoints = reference.points.emplace_back();
    std::vector<bool>& refSeen = reference.converged.emplace_back();
    std::vector<glm::vec3>& envPoints = envmap.points.emplace_back();
    std::vector<bool>& envSeen = envmap.converged.emplace_back();
    for (const scene::Instance& instance : demo.scene.instances)
      for (const scene::Vertex& vertex : demo.scene.meshes[instance.mesh].vertices) {
        const glm::dvec3 v(instance.transform * glm::vec4(vertex.position, 1.0f));
        const glm::dvec3 center(sphere.center);
        const reflection::ExactReflection exactPoint =
            reflection::exactSphereReflection(center, sphere.radii.x, glm::dvec3(camera.eye), v);
        refPoints.push_back(glm::vec3(exactPoint.point));
        refSeen.push_back(exactPoint.visible);
        const reflection::ExactReflection far =
            reflection::exactSphereReflection(center, sphere.radii.x, glm::dvec3(camera.eye), center + 1.0e4 * (v - center));
        envPoints.push_back(glm::vec3(far.point));
        envSeen.push_back(far.visible);
      }
  }
  std::vector<float> shifts;
  for (size_t f = 0; f + 1 < cameras.size(); ++f)
    shifts.push_back(cameraShift(cameras[f], cameras[f + 1], setups[1].boundsMin, setups[1].boundsMax));
  print("ref", names[1], measure(reference, cameras, shifts));
  print("envmap", names[1], measure(envmap, cameras, shifts));
}

}  // namespace
}  // namespace spec::demo

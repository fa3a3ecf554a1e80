// The CPU parts of the host-side reflection code: world-vertex numbering, the
// on-screen test, method names, the iteration image, the cube-face cameras and
// an open reflector's clip plane carried between spaces.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/camera.h"
#include "engine/scene/procedural.h"
#include "samples/host/cube_capture.h"
#include "samples/host/reflector_setup.h"
#include "samples/host/iteration_image.h"
#include "samples/host/reflection_frame.h"
#include "samples/host/world_vertices.h"
#include "reflection/shape/ellipsoid_transform.h"
#include "reflection/solver/reflector_cube_map.h"

namespace spec::passes_test {
namespace {

using namespace spec::reflection;

scene::Scene twoBoxes() {
  scene::Scene s;
  s.meshes.push_back(scene::makeBox(glm::vec3(0.5f)));
  s.materials.emplace_back();
  for (float x : {0.0f, 3.0f}) {
    scene::Instance instance;
    instance.transform[3] = glm::vec4(x, 0.0f, 0.0f, 1.0f);
    s.instances.push_back(instance);
  }
  return s;
}

// The host hands an open bowl's clip plane to the module in the bowl's own
// space, and the module carries it back to world space every frame: points on,
// inside and beyond the plane keep their side under a non-uniform scale, a turn
// and a move, and the round trip returns the plane.
TEST(ClipPlane, FollowsItsReflectorThroughAnAffineTransform) {
  const glm::vec3 origin(0.2f, 1.0f, -0.3f);
  const glm::vec4 clip(glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)), 0.4f);
  const glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, -1.0f, 2.0f)) *
                      glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.0f, 1.0f, 0.0f)) *
                      glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 1.5f));
  const glm::vec4 moved = transformClipPlane(clip, origin, m);
  EXPECT_NEAR(glm::length(glm::vec3(moved)), 1.0f, 1e-5f);
  const glm::vec3 movedOrigin = glm::vec3(m * glm::vec4(origin, 1.0f));
  const glm::vec3 side = glm::normalize(glm::cross(glm::vec3(clip), glm::vec3(0.0f, 0.0f, 1.0f)));
  for (float along : {-0.3f, 0.0f, 0.3f}) {
    const glm::vec3 p = origin + (clip.w + along) * glm::vec3(clip) + 0.8f * side;
    const float before = glm::dot(glm::vec3(clip), p - origin) - clip.w;
    const float after = glm::dot(glm::vec3(moved), glm::vec3(m * glm::vec4(p, 1.0f)) - movedOrigin) - moved.w;
    if (along == 0.0f) EXPECT_NEAR(after, 0.0f, 1e-5f);
    else EXPECT_EQ(before > 0.0f, after > 0.0f) << along;
  }
  const glm::vec4 back = transformClipPlane(moved, movedOrigin, glm::inverse(m));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[i], clip[i], 1e-5f) << i;
  EXPECT_EQ(transformClipPlane(glm::vec4(0.0f, 0.0f, 0.0f, 0.3f), origin, m), glm::vec4(0.0f));
}

TEST(WorldVertices, InstancesOfOneMeshGetTheirOwnRanges) {
  const scene::Scene s = twoBoxes();
  const WorldVertexLayout layout = worldVertexLayout(s);
  ASSERT_EQ(layout.instanceBase.size(), 2u);
  EXPECT_EQ(layout.instanceBase[0], 0u);
  EXPECT_EQ(layout.instanceBase[1], 24u);
  EXPECT_EQ(layout.count, 48u);
  const std::vector<glm::vec4> positions = worldPositions(s, layout);
  ASSERT_EQ(positions.size(), 48u);
  EXPECT_FLOAT_EQ(positions[24].x, s.meshes[0].vertices[0].position.x + 3.0f);
  EXPECT_FLOAT_EQ(positions[24].w, 1.0f);
}

TEST(WorldVertices, BadMeshIndexIsOneLine) {
  scene::Scene s = twoBoxes();
  s.instances[1].mesh = 5;
  try {
    worldVertexLayout(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "instance 1 '': mesh 5 out of range (1 meshes)");
  }
}

TEST(BoundsOnScreen, FrustumTest) {
  scene::Camera camera;  // at (0, 0, 5) looking at the origin
  const glm::mat4 vp = scene::projectionMatrix(camera, 1.0f) * scene::viewMatrix(camera);
  EXPECT_TRUE(boundsOnScreen(vp, glm::vec3(-0.5f), glm::vec3(0.5f)));
  EXPECT_FALSE(boundsOnScreen(vp, {-0.5f, -0.5f, 9.0f}, {0.5f, 0.5f, 10.0f}));  // behind
  EXPECT_FALSE(boundsOnScreen(vp, {99.0f, -0.5f, -0.5f}, {100.0f, 0.5f, 0.5f}));  // far right
  EXPECT_FALSE(boundsOnScreen(vp, {-0.5f, -0.5f, -400.0f}, {0.5f, 0.5f, -300.0f}));  // past far
  EXPECT_TRUE(boundsOnScreen(vp, glm::vec3(-50.0f), glm::vec3(50.0f)));  // around the eye
}

TEST(ReflectionMethodNames, RoundTripAndOneLineError) {
  for (ReflectionMethod m : {ReflectionMethod::Exact, ReflectionMethod::EnvMap, ReflectionMethod::None})
    EXPECT_EQ(parseReflectionMethod(reflectionMethodName(m)), m);
  try {
    parseReflectionMethod("raytrace");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--method: 'raytrace' is not one of exact, envmap, none");
  }
}

TEST(IterationImage, SplatsConvergedVerticesOnly) {
  scene::Camera camera;
  const glm::vec3 seen(0.0f);  // projects to the image centre
  gpu_shared::SolverResult converged{glm::vec4(seen, 1.0f), 3, SPEC_SOLVER_CONVERGED, 0, 0};
  gpu_shared::SolverResult failed{glm::vec4(0.5f, 0.5f, 0.0f, 1.0f), 24, SPEC_SOLVER_MAX_ITERATIONS, 0, 0};
  const gpu_shared::SolverResult results[] = {converged, failed};
  const image::ImageRGBA out = iterationImage(camera, 33, 33, results, 24);
  glm::vec2 pixel, other;
  ASSERT_TRUE(scene::projectToPixel(camera, 33, 33, seen, pixel));
  ASSERT_TRUE(scene::projectToPixel(camera, 33, 33, glm::vec3(failed.pointLength), other));
  EXPECT_EQ(glm::vec3(out.at(uint32_t(pixel.x), uint32_t(pixel.y))), iterationColor(3, 24));
  EXPECT_EQ(glm::vec3(out.at(uint32_t(other.x), uint32_t(other.y))), glm::vec3(0.0f));
  EXPECT_NE(iterationColor(1, 24), iterationColor(24, 24));
  EXPECT_THROW(iterationImage(camera, 33, 33, results, 24, image::ImageRGBA(8, 8)), Error);
  EXPECT_THROW(iterationImage(camera, 33, 33, results, 0), Error);
}

// A face camera must see direction (s, t) of its face at image column s and,
// after the copy's row flip, row t: its right is the direction of increasing s.
TEST(CubeFaceCameras, RightIsIncreasingS) {
  const std::array<scene::Camera, 6> cameras = cubeFaceCameras(glm::vec3(1.0f, 2.0f, 3.0f), 0.1f, 10.0f);
  for (uint32_t f = 0; f < 6; ++f) {
    const glm::vec3 middle = cubeFaceDirection(f, 0.5f, 0.5f);
    const glm::vec3 increasingS = glm::normalize(cubeFaceDirection(f, 1.0f, 0.5f) - middle);
    const glm::vec3 forward = glm::normalize(cameras[f].target - cameras[f].eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, cameras[f].up));
    EXPECT_NEAR(glm::dot(forward, glm::normalize(middle)), 1.0f, 1e-6f) << "face " << f;
    EXPECT_NEAR(glm::dot(right, increasingS), 1.0f, 1e-6f) << "face " << f;
    EXPECT_FLOAT_EQ(cameras[f].yfovDegrees, 90.0f);
  }
}

}  // namespace
}  // namespace spec::passes_test

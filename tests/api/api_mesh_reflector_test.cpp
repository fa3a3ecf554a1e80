// Mesh reflectors through the public API: the cube map of r(d) uploaded
// through the host's command buffer, solved in the reflector's own space while
// the reflector moves; a shape destroyed while a recorded frame uses it; a
// mesh that is not star-shaped around O.
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/image/compare.h"
#include "engine/scene/procedural.h"
#include "samples/host/reflection_frame.h"
#include "reflection/reference/reference_renderer.h"
#include "tests/api/api_test_host.h"
#include "tests/passes/passes_scenes.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

constexpr uint32_t kSize = 128;
constexpr uint32_t kBody = 1;  // teapotScene: floor, body, spout, handle, knob, ball, box

class ApiMeshReflectorTest : public spec::testing::GpuTest {};

image::Mask idMask(const std::vector<uint32_t>& ids, uint32_t instance) {
  return api_test::idMask(ids, instance, kSize);
}

TEST_F(ApiMeshReflectorTest, TeapotMatchesTheReferenceAndFollowsItsOwnMotion) {
  const passes_test::TestScene t = passes_test::teapotScene();
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const Frame still = renderFrame(ctx(), commandPool(), host, t.camera);
  const reference::ReferenceResult stillExpected = referenceOf(t.scene, t.camera, kSize);
  const image::Mask body = both(idMask(still.instanceIds, kBody), idMask(stillExpected.instanceIds, kBody));
  const image::CompareResult stillError = compareOn(still.image, stillExpected.image, body);
  std::printf("teapot vs its reference: mean %.5f over %llu pixels\n", stillError.meanAbsError,
              static_cast<unsigned long long>(stillError.pixelCount));
  EXPECT_GT(stillError.pixelCount, 500u);
  // Measured 0.0121 on lavapipe at 128x128: mostly the red box, 12 triangles
  // whose far corners have no reflection, so whole triangles are dropped.
  EXPECT_LT(stillError.meanAbsError, 0.018);

  // The whole teapot turned by 35 degrees about its axis and slid: its body
  // (the reflector) is solved in its own space through the same cube map.
  const glm::mat4 motion = glm::translate(glm::mat4(1.0f), glm::vec3(-0.15f, 0.0f, -0.1f)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(0, 1, 0));
  for (uint32_t part = kBody; part <= kBody + 3; ++part)
    moveInstance(ctx(), commandPool(), host, part, motion * host.scene.instances[part].transform);
  const Frame moved = renderFrame(ctx(), commandPool(), host, t.camera);
  const reference::ReferenceResult expected = referenceOf(host.scene, t.camera, kSize);
  const image::Mask mask = both(idMask(moved.instanceIds, kBody), idMask(expected.instanceIds, kBody));
  const image::CompareResult error = compareOn(moved.image, expected.image, mask);
  const image::CompareResult stale = compareOn(still.image, expected.image, mask);
  std::printf("moved teapot vs its reference: mean %.4f (the unmoved picture: %.4f) over %llu\n",
              error.meanAbsError, stale.meanAbsError,
              static_cast<unsigned long long>(error.pixelCount));
  EXPECT_GT(error.pixelCount, 500u);
  EXPECT_LT(error.meanAbsError, 0.012);  // measured 0.0064 on lavapipe at 128x128
  EXPECT_LT(error.meanAbsError, 0.5 * stale.meanAbsError);
  destroyTestHost(device(), host);
}

// A shape destroyed after a frame using it was recorded and before that frame
// is submitted: released only once the slot is recorded again, so the
// submission is valid (the validation layer would report a destroyed image).
TEST_F(ApiMeshReflectorTest, ADestroyedShapeOutlivesTheFramesThatUseIt) {
  const passes_test::TestScene t = passes_test::teapotScene();
  TestHost host = createTestHost(ctx(), commandPool(), t.scene, kSize);
  const SpecularReflectorShape shape = host.host.reflectors.at(0).shape;
  const render::FrameHook hook = [&](VkCommandBuffer cmd, const render::FrameTargets& targets) {
    host::recordRenderHost(cmd, host.host, *host.renderer, t.camera, targets, 0);
    specularDestroyReflectorShape(host.host.context, shape);  // the frame is not submitted yet
  };
  const render::RenderedFrame frame =
      render::renderToImage(ctx(), commandPool(), *host.renderer, t.camera, {&hook, 1});
  spec::testing::expectNoValidationMessages(ctx());
  // Using it again is refused; without reflectors the frame records fine, and
  // the shape is released then.
  SpecularFrameDesc desc = host::renderHostFrame(host.host, *host.renderer, t.camera, {kSize, kSize}, 0);
  desc.colorImage = host.renderer->targets.color.image;
  desc.colorView = host.renderer->targets.color.view;
  desc.maskView = host.renderer->targets.instanceId.view;
  desc.maskLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  gpu::submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer c) {
    cmd = c;
    EXPECT_EQ(specularRecordFrame(host.host.context, c, &desc, nullptr), SPECULAR_ERROR_INVALID_ARGUMENT);
    desc.reflectorCount = 0;
    EXPECT_EQ(specularRecordFrame(host.host.context, c, &desc, nullptr), SPECULAR_SUCCESS);
  });
  EXPECT_NE(cmd, VK_NULL_HANDLE);
  host.host.reflectors.clear();
  destroyTestHost(device(), host);
  EXPECT_GT(frame.image.pixels.size(), 0u);
}

TEST_F(ApiMeshReflectorTest, AMeshThatIsNotStarShapedIsRefused) {
  const SpecularContextDesc d = testContextDesc(ctx());
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);

  // A torus around its centre: the rays along the axis miss it.
  const scene::Mesh torus = scene::makeTorus(1.0f, 0.3f, 24, 12);
  std::vector<float> positions, normals;
  for (const scene::Vertex& v : torus.vertices) {
    positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
    normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
  }
  constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  gpu::Buffer p = gpu::createBuffer(ctx(), positions.size() * 4, kStorage, gpu::MemoryDomain::Upload);
  gpu::Buffer n = gpu::createBuffer(ctx(), normals.size() * 4, kStorage, gpu::MemoryDomain::Upload);
  gpu::Buffer i = gpu::createBuffer(ctx(), torus.indices.size() * 4, kStorage, gpu::MemoryDomain::Upload);
  SpecularMeshDesc mesh{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(SpecularMeshDesc)};
  mesh.vertexCount = uint32_t(torus.vertices.size());
  mesh.positions = {p.buffer, 0, 12, VK_FORMAT_R32G32B32_SFLOAT};
  mesh.normals = {n.buffer, 0, 12, VK_FORMAT_R32G32B32_SFLOAT};
  mesh.indexBuffer = i.buffer;
  mesh.indexType = VK_INDEX_TYPE_UINT32;
  mesh.indexCount = uint32_t(torus.indices.size());
  SpecularMesh handle = nullptr;
  ASSERT_EQ(specularCreateMesh(context, &mesh, &handle), SPECULAR_SUCCESS);
  SpecularReflectorShapeDesc shape{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                                   sizeof(SpecularReflectorShapeDesc)};
  shape.kind = SPECULAR_REFLECTOR_MESH;
  shape.mesh = handle;
  shape.cubeFaceSize = 16;
  shape.cpuPositions = positions.data();
  shape.cpuNormals = normals.data();
  shape.cpuIndices = torus.indices.data();
  SpecularReflectorShape reflector = nullptr;
  gpu::submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    shape.uploadCommandBuffer = cmd;
    EXPECT_EQ(specularCreateReflectorShape(context, &shape, &reflector),
              SPECULAR_ERROR_NOT_STAR_SHAPED);
  });
  EXPECT_EQ(reflector, nullptr);
  specularDestroyContext(context);
  for (gpu::Buffer* b : {&p, &n, &i}) gpu::destroyBuffer(device(), *b);
}

}  // namespace
}  // namespace spec::api_test

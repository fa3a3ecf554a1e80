// The API's boundary: the version, the requirements query (only what is used,
// formats checked), and calls that must be refused with a result code and one
// log line instead of a crash.
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gpu/buffer.h"
#include "specular/reflections.h"
#include "tests/api/api_test_host.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

class ApiBoundaryTest : public spec::testing::GpuTest {
 protected:
  SpecularRequirements query(VkFormat color = VK_FORMAT_UNDEFINED) {
    SpecularRequirements r{SPECULAR_STRUCT_TYPE_REQUIREMENTS, sizeof(SpecularRequirements)};
    r.colorFormat = color;
    EXPECT_EQ(specularQueryRequirements(ctx().instance, ctx().physicalDevice, vkGetInstanceProcAddr, &r),
              SPECULAR_SUCCESS);
    return r;
  }

  SpecularContextDesc contextDesc() {
    SpecularContextDesc d = testContextDesc(ctx(), 2);
    d.colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    d.log = [](SpecularLogLevel, const char* message, void* user) {
      static_cast<std::vector<std::string>*>(user)->push_back(message);
    };
    d.logUserData = &log;
    return d;
  }

  std::vector<std::string> log;
};

TEST_F(ApiBoundaryTest, VersionIsTheHeaders) {
  EXPECT_EQ(specularGetVersion(), SPECULAR_HEADER_VERSION);
  EXPECT_STREQ(specularResultName(SPECULAR_ERROR_STRUCT_VERSION), "SPECULAR_ERROR_STRUCT_VERSION");
}

TEST_F(ApiBoundaryTest, RequirementsAskOnlyForWhatIsUsed) {
  const SpecularRequirements r = query(VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(r.supported, VK_TRUE) << r.reason;
  EXPECT_EQ(r.apiVersion, VK_API_VERSION_1_3);
  const std::string features = r.featureNames;
  EXPECT_NE(features.find("synchronization2"), std::string::npos);
  EXPECT_NE(features.find("drawIndirectFirstInstance"), std::string::npos);
  for (const char* unused : {"vertexPipelineStoresAndAtomics", "fragmentStoresAndAtomics", "multiDrawIndirect"})
    EXPECT_EQ(features.find(unused), std::string::npos) << unused;
  EXPECT_NE(std::string(r.formatFeatureNames).find("COLOR_ATTACHMENT_BLEND"), std::string::npos);

  VkPhysicalDeviceFeatures f10{};
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  ASSERT_EQ(specularEnableRequiredFeatures(&f10, nullptr, &f13), SPECULAR_SUCCESS);
  EXPECT_TRUE(f13.synchronization2 && f13.dynamicRendering && f13.maintenance4 &&
              f10.drawIndirectFirstInstance);
  EXPECT_FALSE(f10.vertexPipelineStoresAndAtomics || f10.fragmentStoresAndAtomics ||
               f10.multiDrawIndirect);
}

TEST_F(ApiBoundaryTest, AColourFormatWithoutBlendingIsRefused) {
  // Integer formats never blend.
  const SpecularRequirements r = query(VK_FORMAT_R32_UINT);
  EXPECT_EQ(r.supported, VK_FALSE);
  EXPECT_NE(std::string(r.reason).find("COLOR_ATTACHMENT_BLEND"), std::string::npos) << r.reason;

  SpecularContextDesc d = contextDesc();
  d.colorFormat = VK_FORMAT_R32_UINT;
  SpecularContext context = reinterpret_cast<SpecularContext>(1);
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_UNSUPPORTED_FORMAT);
  EXPECT_EQ(context, nullptr);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("COLOR_ATTACHMENT_BLEND"), std::string::npos) << log[0];
}

// The edge settings of version 0.3: checked by field, and a host built
// against 0.2 (its structSize ends before them) gets their defaults.
TEST_F(ApiBoundaryTest, EdgeSettingsAreCheckedAndAnOlderHostGetsTheirDefaults) {
  SpecularContext context = nullptr;
  const auto refused = [&](SpecularContextDesc d, const char* field) {
    EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_INVALID_ARGUMENT) << field;
    ASSERT_FALSE(log.empty());
    EXPECT_NE(log.back().find(field), std::string::npos) << log.back();
    EXPECT_EQ(context, nullptr);
  };
  SpecularContextDesc d = contextDesc();
  d.edges = static_cast<SpecularEdges>(7);
  refused(d, "desc.edges");
  d = contextDesc();
  d.refineLevels = 9;
  refused(d, "desc.refineLevels");
  d = contextDesc();
  d.refinePixels = std::nanf("");
  refused(d, "desc.refinePixels");
  d = contextDesc();
  d.refinePixels = -1.0f;
  refused(d, "desc.refinePixels");
  d = contextDesc();
  d.edges = static_cast<SpecularEdges>(7);  // beyond a 0.2 host's structSize: never read
  d.structSize = offsetof(SpecularContextDesc, edges);
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  specularDestroyContext(context);
}

TEST_F(ApiBoundaryTest, BadDescriptionsAreRefusedWithTheirField) {
  SpecularContextDesc d = contextDesc();
  SpecularContext context = nullptr;
  d.sType = SPECULAR_STRUCT_TYPE_MESH_DESC;
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_STRUCT_VERSION);
  d = contextDesc();
  d.structSize = 8;
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_STRUCT_VERSION);
  d = contextDesc();
  d.framesInFlight = 0;
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("framesInFlight"), std::string::npos) << log.back();
  d = contextDesc();
  d.getDeviceProcAddr = nullptr;
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(specularCreateContext(nullptr, &context), SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(context, nullptr);
}

TEST_F(ApiBoundaryTest, MisuseOfALiveContextIsRefused) {
  SpecularContextDesc d = contextDesc();
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);

  // A vertex buffer smaller than stride x count.
  gpu::Buffer small = gpu::createBuffer(ctx(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                        gpu::MemoryDomain::DeviceLocal);
  SpecularMeshDesc mesh{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(SpecularMeshDesc)};
  mesh.vertexCount = 100;
  mesh.positions = {small.buffer, 0, 12, VK_FORMAT_R32G32B32_SFLOAT};
  mesh.normals = {small.buffer, 0, 12, VK_FORMAT_R32G32B32_SFLOAT};
  mesh.indexBuffer = small.buffer;
  mesh.indexType = VK_INDEX_TYPE_UINT32;
  mesh.indexCount = 3;
  SpecularMesh handle = nullptr;
  EXPECT_EQ(specularCreateMesh(context, &mesh, &handle), SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(handle, nullptr);
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("beyond the buffer"), std::string::npos) << log.back();
  mesh.vertexCount = 5;  // 60 bytes: fits
  ASSERT_EQ(specularCreateMesh(context, &mesh, &handle), SPECULAR_SUCCESS);

  // A frame naming a slot that does not exist, or a mesh of nobody.
  SpecularFrameDesc frame{SPECULAR_STRUCT_TYPE_FRAME_DESC, sizeof(SpecularFrameDesc)};
  frame.frameSlot = 2;
  EXPECT_EQ(specularRecordFrame(context, reinterpret_cast<VkCommandBuffer>(1), &frame, nullptr),
            SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(log.back().find("frameSlot"), std::string::npos) << log.back();
  EXPECT_EQ(specularRecordFrame(nullptr, reinterpret_cast<VkCommandBuffer>(1), &frame, nullptr),
            SPECULAR_ERROR_INVALID_ARGUMENT);
  // An ellipsoid whose O lies outside it: not star-shaped around O.
  SpecularReflectorShapeDesc shape{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                                   sizeof(SpecularReflectorShapeDesc)};
  shape.kind = SPECULAR_REFLECTOR_ELLIPSOID;
  shape.radii[0] = shape.radii[1] = shape.radii[2] = 1.0f;
  shape.origin[0] = 2.0f;
  SpecularReflectorShape reflector = nullptr;
  EXPECT_EQ(specularCreateReflectorShape(context, &shape, &reflector), SPECULAR_ERROR_NOT_STAR_SHAPED);
  EXPECT_NE(log.back().find("outside"), std::string::npos) << log.back();
  // An open reflector's clip plane needs a unit normal.
  shape.origin[0] = 0.0f;
  shape.clipPlane[1] = 2.0f;
  EXPECT_EQ(specularCreateReflectorShape(context, &shape, &reflector), SPECULAR_ERROR_INVALID_ARGUMENT);
  EXPECT_NE(log.back().find("clipPlane"), std::string::npos) << log.back();
  // A host compiled against 0.1.0 has no clipPlane: whatever lies beyond its
  // structSize is not read.
  shape.structSize = offsetof(SpecularReflectorShapeDesc, clipPlane);
  shape.clipPlane[1] = std::nanf("");
  ASSERT_EQ(specularCreateReflectorShape(context, &shape, &reflector), SPECULAR_SUCCESS);
  specularDestroyReflectorShape(context, reflector);

  specularDestroyMesh(context, handle);
  specularDestroyMesh(context, handle);  // twice: ignored
  specularDestroyContext(context);
  gpu::destroyBuffer(device(), small);
}

}  // namespace
}  // namespace spec::api_test

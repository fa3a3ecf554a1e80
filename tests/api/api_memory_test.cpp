// The module's memory on the host's device: a few large blocks sub-allocated
// (not one vkAllocateMemory per resource), the host's VkAllocationCallbacks
// used for every object and all freed by specularDestroyContext, and a
// device-memory budget the module cannot meet failing as a named
// SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY that leaves the context usable.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "specular/reflections.h"
#include "tests/api/api_memory_host.h"
#include "tests/api/api_test_host.h"
#include "tests/support/gpu_test.h"

namespace spec::api_test {
namespace {

// Host allocation callbacks that count and remember every live allocation.
struct CountingAllocator {
  std::map<void*, size_t> live;
  size_t allocations = 0;

  static void* allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
    void* p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    if (!p) return nullptr;
    auto* self = static_cast<CountingAllocator*>(user);
    self->live[p] = size;
    ++self->allocations;
    return p;
  }
  static void release(void* user, void* p) {
    if (!p) return;
    static_cast<CountingAllocator*>(user)->live.erase(p);
    std::free(p);
  }
  static void* reallocate(void* user, void* old, size_t size, size_t alignment,
                          VkSystemAllocationScope scope) {
    if (!old) return allocate(user, size, alignment, scope);
    if (size == 0) {
      release(user, old);
      return nullptr;
    }
    void* p = allocate(user, size, alignment, scope);
    if (!p) return nullptr;
    auto* self = static_cast<CountingAllocator*>(user);
    std::memcpy(p, old, std::min(size, self->live[old]));
    release(user, old);
    return p;
  }

  VkAllocationCallbacks callbacks() {
    VkAllocationCallbacks c{};
    c.pUserData = this;
    c.pfnAllocation = allocate;
    c.pfnReallocation = reallocate;
    c.pfnFree = release;
    return c;
  }
};

class ApiMemoryTest : public spec::testing::GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    host = createMemoryHost(ctx(), 16);
  }
  void TearDown() override {
    destroyMemoryHost(device(), host);
    GpuTest::TearDown();
  }

  SpecularContextDesc contextDesc(uint32_t framesInFlight) {
    SpecularContextDesc d = testContextDesc(ctx(), framesInFlight);
    d.colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    d.log = [](SpecularLogLevel, const char* message, void* user) {
      static_cast<std::vector<std::string>*>(user)->push_back(message);
    };
    d.logUserData = &log;
    return d;
  }

  // A mesh of the host's grid and a sphere shape on `context`.
  void createObjects(SpecularContext context) {
    const SpecularMeshDesc meshDesc = gridMeshDesc(host);
    ASSERT_EQ(specularCreateMesh(context, &meshDesc, &mesh), SPECULAR_SUCCESS);
    const SpecularReflectorShapeDesc shapeDesc = sphereShapeDesc();
    ASSERT_EQ(specularCreateReflectorShape(context, &shapeDesc, &shape), SPECULAR_SUCCESS);
  }

  SpecularResult frame(SpecularContext context, uint32_t instances, uint32_t reflectors,
                       uint32_t slot, SpecularFrameStats* stats = nullptr) {
    MemoryFrame f = memoryFrame(host, mesh, shape, instances, reflectors, slot);
    return recordMemoryFrame(ctx(), commandPool(), host, context, f, stats);
  }

  MemoryHost host;
  SpecularMesh mesh = nullptr;
  SpecularReflectorShape shape = nullptr;
  std::vector<std::string> log;
};

// Two frame slots of 16 reflectors hold 2 x (3 images + 5 buffers + 16 x 4
// buffers) = 144 resources, plus the context's two stand-in images.
constexpr uint32_t kReflectors = 16;
constexpr uint32_t kSlotResources = 2 * (3 + 5 + kReflectors * 4);

TEST_F(ApiMemoryTest, ManyResourcesShareAFewDeviceMemoryBlocks) {
  SpecularContextDesc d = contextDesc(2);
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  createObjects(context);
  SpecularFrameStats stats{SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof(SpecularFrameStats)};
  ASSERT_EQ(frame(context, 3, kReflectors, 0, &stats), SPECULAR_SUCCESS) << log.back();
  ASSERT_EQ(frame(context, 3, kReflectors, 1, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_EQ(stats.reflectorsOnScreen, kReflectors);
  // Default 64 MiB blocks: one per memory type used (device-local, upload).
  EXPECT_GE(stats.memoryAllocateCalls, 1u);
  EXPECT_LE(stats.memoryAllocateCalls, 3u);
  EXPECT_EQ(stats.memoryBlocks, stats.memoryAllocateCalls);
  EXPECT_GT(stats.memoryUsedBytes, 0u);
  EXPECT_LE(stats.memoryUsedBytes, stats.memoryBlockBytes);
  specularDestroyContext(context);

  // The same frames with blocks smaller than any resource: each resource
  // gets a block of its own, so the count above is of real allocations.
  d.memoryBlockSize = 1;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  createObjects(context);
  ASSERT_EQ(frame(context, 3, kReflectors, 0, &stats), SPECULAR_SUCCESS) << log.back();
  ASSERT_EQ(frame(context, 3, kReflectors, 1, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_GE(stats.memoryAllocateCalls, kSlotResources);
  specularDestroyContext(context);
}

TEST_F(ApiMemoryTest, AnOlderHostsFrameStatsGetNoMemoryFields) {
  SpecularContextDesc d = contextDesc(1);
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  createObjects(context);
  SpecularFrameStats stats{SPECULAR_STRUCT_TYPE_FRAME_STATS,
                           uint32_t(offsetof(SpecularFrameStats, memoryAllocateCalls))};
  stats.memoryAllocateCalls = 12345;  // beyond its structSize: must stay untouched
  ASSERT_EQ(frame(context, 1, 1, 0, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_EQ(stats.reflectorsOnScreen, 1u);
  EXPECT_EQ(stats.memoryAllocateCalls, 12345u);
  specularDestroyContext(context);
}

TEST_F(ApiMemoryTest, EveryHostAllocationIsFreedByDestroyContext) {
  CountingAllocator allocator;
  const VkAllocationCallbacks callbacks = allocator.callbacks();
  SpecularContextDesc d = contextDesc(2);
  d.allocationCallbacks = &callbacks;
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  const size_t afterCreate = allocator.allocations;
  EXPECT_GT(afterCreate, 0u) << "pipelines, layouts, samplers and stand-ins are the host's allocations";
  createObjects(context);
  ASSERT_EQ(frame(context, 2, 2, 0), SPECULAR_SUCCESS) << log.back();
  ASSERT_EQ(frame(context, 2, 2, 1), SPECULAR_SUCCESS) << log.back();
  EXPECT_GT(allocator.allocations, afterCreate) << "the frame slots' buffers and images";
  EXPECT_FALSE(allocator.live.empty());
  specularDestroyContext(context);
  EXPECT_TRUE(allocator.live.empty()) << allocator.live.size() << " host allocations left";
}

TEST_F(ApiMemoryTest, ABudgetTooSmallForTheSceneIsANamedOutOfMemoryError) {
  CountingAllocator allocator;
  const VkAllocationCallbacks callbacks = allocator.callbacks();
  SpecularContextDesc d = contextDesc(1);
  d.allocationCallbacks = &callbacks;

  // Not even the context's own 1x1 stand-in images fit in one byte.
  d.deviceMemoryBudget = 1;
  SpecularContext context = nullptr;
  EXPECT_EQ(specularCreateContext(&d, &context), SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY);
  EXPECT_EQ(context, nullptr);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log.back().find("stand-in"), std::string::npos) << log.back();
  EXPECT_NE(log.back().find("budget of 1 bytes"), std::string::npos) << log.back();
  EXPECT_TRUE(allocator.live.empty()) << "a failed creation leaks nothing";

  // 4 MiB: enough for a small frame, not for 300 instances of a 256-vertex
  // grid (76,800 world vertices: 1,228,800 bytes of local positions and twice
  // that of solver results per reflector, for 4 reflectors).
  d.deviceMemoryBudget = 4u << 20;
  log.clear();
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  createObjects(context);
  SpecularFrameStats stats{SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof(SpecularFrameStats)};
  ASSERT_EQ(frame(context, 2, 1, 0, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_LE(stats.memoryBlockBytes, d.deviceMemoryBudget);

  EXPECT_EQ(frame(context, 300, 4, 0), SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY);
  ASSERT_EQ(log.size(), 1u) << "one line per failure";
  const std::string& line = log.back();
  EXPECT_NE(line.find("specularRecordFrame"), std::string::npos) << line;
  EXPECT_NE(line.find("76800 world vertices"), std::string::npos) << line;
  EXPECT_NE(line.find(" bytes)"), std::string::npos) << line;
  EXPECT_NE(line.find("budget of 4194304 bytes"), std::string::npos) << line;

  // The context is still usable, and in the same slot.
  ASSERT_EQ(frame(context, 2, 1, 0, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_EQ(stats.reflectorsOnScreen, 1u);
  EXPECT_LE(stats.memoryBlockBytes, d.deviceMemoryBudget);
  specularDestroyContext(context);
  EXPECT_TRUE(allocator.live.empty()) << allocator.live.size() << " host allocations left";
}

TEST_F(ApiMemoryTest, AFrameBeyondTheStorageBufferRangeIsRefusedByItsSize) {
  SpecularContextDesc d = contextDesc(1);
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  createObjects(context);
  // One reflector's solver results (32 bytes a world vertex) just beyond the
  // device's maxStorageBufferRange, from instances of a 128 x 128 grid.
  MemoryHost big = createMemoryHost(ctx(), 128);
  const SpecularMeshDesc bigDesc = gridMeshDesc(big);
  SpecularMesh bigMesh = nullptr;
  ASSERT_EQ(specularCreateMesh(context, &bigDesc, &bigMesh), SPECULAR_SUCCESS);
  const uint64_t range = ctx().properties.limits.maxStorageBufferRange;
  const uint32_t instances = uint32_t(range / 32 / big.vertexCount + 1);
  const uint64_t vertices = uint64_t(instances) * big.vertexCount;
  MemoryFrame f = memoryFrame(big, bigMesh, shape, instances, 1, 0);
  EXPECT_EQ(recordMemoryFrame(ctx(), commandPool(), big, context, f, nullptr),
            SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY);
  ASSERT_EQ(log.size(), 1u);
  const std::string expected = "solver results of " + std::to_string(vertices) +
                               " world vertices (" + std::to_string(vertices * 32) + " bytes)";
  EXPECT_NE(log.back().find(expected), std::string::npos) << log.back();
  EXPECT_NE(log.back().find("maxStorageBufferRange"), std::string::npos) << log.back();
  // Refused before anything of that size was allocated; a frame that fits works.
  SpecularFrameStats stats{SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof(SpecularFrameStats)};
  ASSERT_EQ(frame(context, 2, 1, 0, &stats), SPECULAR_SUCCESS) << log.back();
  EXPECT_LT(stats.memoryBlockBytes, vertices * 16);
  specularDestroyContext(context);
  destroyMemoryHost(device(), big);
}

TEST_F(ApiMemoryTest, AMeshReflectorsCubeMapOverTheBudgetIsNamedAndLeaksNothing) {
  CountingAllocator allocator;
  const VkAllocationCallbacks callbacks = allocator.callbacks();
  SpecularContextDesc d = contextDesc(1);
  d.allocationCallbacks = &callbacks;
  d.deviceMemoryBudget = 1u << 20;
  SpecularContext context = nullptr;
  ASSERT_EQ(specularCreateContext(&d, &context), SPECULAR_SUCCESS);
  // An octahedron around the origin (closed, star-shaped), position = normal.
  const std::vector<float> positions = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  const std::vector<uint32_t> indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                                         2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  std::vector<float> interleaved;
  for (size_t v = 0; v < 6; ++v)
    for (int twice = 0; twice < 2; ++twice)
      interleaved.insert(interleaved.end(), positions.begin() + 3 * v, positions.begin() + 3 * v + 3);
  gpu::Buffer vertices = gpu::createBuffer(ctx(), interleaved.size() * sizeof(float),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
  std::memcpy(vertices.mapped, interleaved.data(), interleaved.size() * sizeof(float));
  gpu::Buffer indexBuffer = gpu::createBuffer(ctx(), indices.size() * sizeof(uint32_t),
                                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryDomain::Upload);
  std::memcpy(indexBuffer.mapped, indices.data(), indices.size() * sizeof(uint32_t));
  SpecularMeshDesc meshDesc{SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof(SpecularMeshDesc)};
  meshDesc.vertexCount = 6;
  meshDesc.positions = {vertices.buffer, 0, 24, VK_FORMAT_R32G32B32_SFLOAT};
  meshDesc.normals = {vertices.buffer, 12, 24, VK_FORMAT_R32G32B32_SFLOAT};
  meshDesc.indexBuffer = indexBuffer.buffer;
  meshDesc.indexType = VK_INDEX_TYPE_UINT32;
  meshDesc.indexCount = uint32_t(indices.size());
  meshDesc.closed = VK_TRUE;
  SpecularMesh octahedron = nullptr;
  ASSERT_EQ(specularCreateMesh(context, &meshDesc, &octahedron), SPECULAR_SUCCESS);

  SpecularReflectorShapeDesc shapeDesc{SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC,
                                       sizeof(SpecularReflectorShapeDesc)};
  shapeDesc.kind = SPECULAR_REFLECTOR_MESH;
  shapeDesc.mesh = octahedron;
  shapeDesc.cpuPositions = positions.data();
  shapeDesc.cpuIndices = indices.data();
  // 256^2 x 6 RGBA32F texels: 6 MiB, over the 1 MiB budget; 32^2: 96 KiB.
  shapeDesc.cubeFaceSize = 256;
  SpecularReflectorShape meshShape = nullptr;
  gpu::submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    shapeDesc.uploadCommandBuffer = cmd;
    EXPECT_EQ(specularCreateReflectorShape(context, &shapeDesc, &meshShape),
              SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY);
    shapeDesc.cubeFaceSize = 32;
    EXPECT_EQ(specularCreateReflectorShape(context, &shapeDesc, &meshShape), SPECULAR_SUCCESS)
        << log.back();
  });
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.front().find("cube map (6291456 bytes)"), std::string::npos) << log.front();
  EXPECT_NE(meshShape, nullptr);
  specularDestroyContext(context);
  EXPECT_TRUE(allocator.live.empty()) << allocator.live.size() << " host allocations left";
  gpu::destroyBuffer(device(), vertices);
  gpu::destroyBuffer(device(), indexBuffer);
}

}  // namespace
}  // namespace spec::api_test

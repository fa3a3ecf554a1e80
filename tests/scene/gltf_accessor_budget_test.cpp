// The accessor reader's budget, tested on the reader itself: reaching the
// loader's real limit (1 GiB of accessor data) would take a file naming one
// buffer view from thousands of primitives, too slow for a unit test.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/scene/gltf/accessor.h"

namespace spec::scene::gltf {
namespace {

// One buffer of three vec3 and one accessor over it.
tinygltf::Model threePositions() {
  tinygltf::Model model;
  const float xyz[9] = {0, 0, 0, 0, 0, 1, 1, 0, 0};
  model.buffers.resize(1);
  model.buffers[0].data.resize(sizeof(xyz));
  std::memcpy(model.buffers[0].data.data(), xyz, sizeof(xyz));
  model.bufferViews.resize(1);
  model.bufferViews[0].buffer = 0;
  model.bufferViews[0].byteLength = sizeof(xyz);
  model.accessors.resize(1);
  model.accessors[0].bufferView = 0;
  model.accessors[0].componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  model.accessors[0].type = TINYGLTF_TYPE_VEC3;
  model.accessors[0].count = 3;
  return model;
}

TEST(GltfAccessorBudget, ReadsAreChargedUntilTheBudgetIsSpent) {
  const tinygltf::Model model = threePositions();
  AccessorReader reader(model, "shared.gltf", 1000, 100);  // room for two reads of 36 bytes, not three
  EXPECT_EQ(reader.readVec3(0, "POSITION").size(), 3u);
  EXPECT_EQ(reader.readVec3(0, "POSITION").size(), 3u);
  try {
    reader.readVec3(0, "POSITION");
    ADD_FAILURE() << "the third read fit a budget of 100 bytes";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "shared.gltf: POSITION accessor 0: 3 elements of 12 bytes (36 bytes) would take the scene past "
                 "the loader's limit of 100 bytes of accessor data (72 read before)");
  }
}

TEST(GltfAccessorBudget, ZerosWithoutABufferViewAreChargedToo) {
  tinygltf::Model model = threePositions();
  model.accessors[0].bufferView = -1;
  model.accessors[0].count = 10;
  AccessorReader reader(model, "zeros.gltf", 1000, 200);
  EXPECT_EQ(reader.readVec3(0, "POSITION").size(), 10u);  // 120 bytes
  EXPECT_THROW(reader.readVec3(0, "POSITION"), Error);
}

}  // namespace
}  // namespace spec::scene::gltf

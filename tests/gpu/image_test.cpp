// Image round trips: RGBA32F 2D, cube map faces, and depth/stencil readback.
#include <cstdint>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/image_transfer.h"
#include "engine/gpu/sampler.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::gpu {
namespace {

using ImageTest = spec::testing::GpuTest;

// Distinct, non-trivial values per texel, channel and layer (exact in float).
std::vector<float> pattern(uint32_t width, uint32_t height, uint32_t layers) {
  std::vector<float> values(size_t(width) * height * layers * 4);
  for (size_t i = 0; i < values.size(); ++i) values[i] = float(i % 4093) * 0.25f - 100.0f;
  return values;
}

TEST_F(ImageTest, Rgba32fUploadThenReadBackIsIdentical) {
  const VkExtent2D extent{64, 48};  // not square: catches swapped rows and columns
  const std::vector<float> pixels = pattern(extent.width, extent.height, 1);
  Image image = createImage2D(ctx(), extent, VK_FORMAT_R32G32B32A32_SFLOAT,
                              VK_IMAGE_USAGE_SAMPLED_BIT);
  EXPECT_EQ(texelSize(image.format), 16u);
  uploadImage(ctx(), commandPool(), image, pixels.data(), pixels.size() * sizeof(float),
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  const std::vector<float> back = readImageRGBA32F(ctx(), commandPool(), image,
                                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(back, pixels);
  if (back != pixels && back.size() == pixels.size())
    spec::testing::writeTestImage("readback", extent.width, extent.height, back.data());
  destroyImage(device(), image);
}

TEST_F(ImageTest, CubeFacesRoundTripSeparately) {
  constexpr uint32_t kFace = 16;
  const std::vector<float> pixels = pattern(kFace, kFace, 6);
  Image cube = createCubeImage(ctx(), kFace, VK_FORMAT_R32G32B32A32_SFLOAT,
                               VK_IMAGE_USAGE_SAMPLED_BIT);
  EXPECT_EQ(cube.layers, 6u);
  uploadImage(ctx(), commandPool(), cube, pixels.data(), pixels.size() * sizeof(float),
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  const size_t faceFloats = size_t(kFace) * kFace * 4;
  for (uint32_t face = 0; face < 6; ++face) {
    const std::vector<float> back = readImageRGBA32F(
        ctx(), commandPool(), cube, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, face);
    const std::vector<float> expected(pixels.begin() + face * faceFloats,
                                      pixels.begin() + (face + 1) * faceFloats);
    EXPECT_EQ(back, expected) << "face " << face;
  }
  // A per-face view, as a renderer of one face would use.
  VkImageView faceView = createImageView(device(), cube.image, VK_IMAGE_VIEW_TYPE_2D, cube.format,
                                         VK_IMAGE_ASPECT_COLOR_BIT, 2, 1);
  EXPECT_NE(faceView, VK_NULL_HANDLE);
  vkDestroyImageView(device(), faceView, nullptr);
  destroyImage(device(), cube);
}

TEST_F(ImageTest, DepthAndStencilAspectsReadBack) {
  const VkExtent2D extent{32, 16};
  Image depth = createDepthStencilImage(ctx(), extent, VK_IMAGE_USAGE_SAMPLED_BIT |
                                                           VK_IMAGE_USAGE_TRANSFER_DST_BIT);
  ASSERT_NE(depth.depthView, VK_NULL_HANDLE);
  EXPECT_EQ(depth.aspect, VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
  submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    transitionImage(cmd, depth.image, depth.aspect, image_use::Undefined,
                    image_use::TransferDestination);
    const VkClearDepthStencilValue clear{0.25f, 7};
    const VkImageSubresourceRange range{depth.aspect, 0, 1, 0, 1};
    vkCmdClearDepthStencilImage(cmd, depth.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clear, 1,
                                &range);
    transitionImage(cmd, depth.image, depth.aspect, image_use::TransferDestination,
                    image_use::FragmentSampled);
  });
  const std::vector<uint8_t> depthBytes =
      readImage(ctx(), commandPool(), depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0,
                VK_IMAGE_ASPECT_DEPTH_BIT);
  ASSERT_EQ(depthBytes.size(), size_t(extent.width) * extent.height * sizeof(float));
  std::vector<float> depths(depthBytes.size() / sizeof(float));
  std::memcpy(depths.data(), depthBytes.data(), depthBytes.size());
  EXPECT_EQ(depths, std::vector<float>(depths.size(), 0.25f));

  const std::vector<uint8_t> stencil =
      readImage(ctx(), commandPool(), depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0,
                VK_IMAGE_ASPECT_STENCIL_BIT);
  EXPECT_EQ(stencil, std::vector<uint8_t>(size_t(extent.width) * extent.height, 7));
  destroyImage(device(), depth);
}

TEST_F(ImageTest, SamplersForTexturesAndShadowMaps) {
  VkSampler texture = createSampler(device());
  VkSampler shadow = createSampler(device(), {.filter = VK_FILTER_LINEAR,
                                              .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                              .compare = true});
  EXPECT_NE(texture, VK_NULL_HANDLE);
  EXPECT_NE(shadow, VK_NULL_HANDLE);
  if (ctx().samplerAnisotropy) {
    VkSampler anisotropic = createSampler(device(), {.maxAnisotropy = 4.0f});
    EXPECT_NE(anisotropic, VK_NULL_HANDLE);
    vkDestroySampler(device(), anisotropic, nullptr);
  }
  vkDestroySampler(device(), shadow, nullptr);
  vkDestroySampler(device(), texture, nullptr);
}

TEST_F(ImageTest, BadArgumentsAreClearErrors) {
  EXPECT_THROW(createImage2D(ctx(), {0, 8}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT),
               spec::Error);
  EXPECT_THROW(createImage2D(ctx(), {8, 8}, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT),
               spec::Error);
  Image image = createImage2D(ctx(), {8, 8}, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT);
  std::vector<uint8_t> tooFew(8 * 8 * 4 - 1);
  EXPECT_THROW(uploadImage(ctx(), commandPool(), image, tooFew.data(), tooFew.size(),
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
               spec::Error);
  EXPECT_THROW(readImage(ctx(), commandPool(), image, VK_IMAGE_LAYOUT_UNDEFINED), spec::Error);
  EXPECT_THROW(readImage(ctx(), commandPool(), image, VK_IMAGE_LAYOUT_GENERAL, 1), spec::Error);
  EXPECT_THROW(readImageRGBA32F(ctx(), commandPool(), image, VK_IMAGE_LAYOUT_GENERAL),
               spec::Error);
  EXPECT_THROW(texelSize(VK_FORMAT_ASTC_4x4_UNORM_BLOCK), spec::Error);
  destroyImage(device(), image);
}

}  // namespace
}  // namespace spec::gpu

// A graphics pipeline with dynamic rendering draws known values: colour, depth
// test and write, stencil write, vertex input from a buffer.
#include <cstdint>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/commands.h"
#include "engine/gpu/context.h"
#include "engine/gpu/image.h"
#include "engine/gpu/image_transfer.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/shader_module.h"
#include "gpu_test_color_frag.spv.h"
#include "gpu_test_position_vert.spv.h"
#include "tests/support/gpu_test.h"
#include "tests/support/test_output.h"

namespace spec::gpu {
namespace {

using GraphicsTest = spec::testing::GpuTest;

constexpr VkFormat kColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;

// A triangle that covers the whole viewport at clip depth z: no edge pixels.
std::vector<float> fullScreenTriangle(float z) { return {-1, -1, z, 3, -1, z, -1, 3, z}; }

TEST_F(GraphicsTest, DepthTestedDrawsWriteTheKnownValues) {
  const VkExtent2D extent{32, 24};
  Image color = createImage2D(ctx(), extent, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  Image depth = createDepthStencilImage(ctx(), extent, 0, kDepthFormat);

  std::vector<float> vertices = fullScreenTriangle(0.5f);
  const std::vector<float> behind = fullScreenTriangle(0.75f);
  vertices.insert(vertices.end(), behind.begin(), behind.end());
  Buffer vertexBuffer = createBuffer(ctx(), vertices.size() * sizeof(float),
                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryDomain::DeviceLocal);
  uploadToBuffer(ctx(), commandPool(), vertexBuffer, vertices.data(),
                 vertices.size() * sizeof(float));

  VkShaderModule vertex = createShaderModule(device(), spv_gpu_test_position_vert);
  VkShaderModule fragment = createShaderModule(device(), spv_gpu_test_color_frag);
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4 * sizeof(float)};
  VkPipelineLayout layout = createPipelineLayout(device(), {}, {&push, 1});
  GraphicsPipelineDesc desc;
  desc.vertexShader = vertex;
  desc.fragmentShader = fragment;
  desc.vertexBindings = {{0, 3 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertexAttributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
  desc.cullMode = VK_CULL_MODE_NONE;
  desc.depthCompare = VK_COMPARE_OP_LESS;
  desc.stencilTest = true;
  desc.stencilFront = desc.stencilBack =
      stencilState(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_REPLACE, 5);
  desc.colorFormats = {kColorFormat};
  desc.depthFormat = kDepthFormat;
  desc.stencilFormat = kDepthFormat;
  VkPipeline pipeline = createGraphicsPipeline(device(), layout, desc);

  submitAndWait(ctx(), commandPool(), [&](VkCommandBuffer cmd) {
    const VkImageMemoryBarrier2 toAttachments[] = {
        makeImageBarrier(color.image, color.aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                         image_use::ColorAttachment.layout, VK_PIPELINE_STAGE_2_NONE,
                         VK_ACCESS_2_NONE, image_use::ColorAttachment.stage,
                         image_use::ColorAttachment.access),
        makeImageBarrier(depth.image, depth.aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                         image_use::DepthStencilAttachment.layout, VK_PIPELINE_STAGE_2_NONE,
                         VK_ACCESS_2_NONE, image_use::DepthStencilAttachment.stage,
                         image_use::DepthStencilAttachment.access)};
    pipelineBarrier(cmd, {}, toAttachments);

    VkRenderingAttachmentInfo colorAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colorAttachment.imageView = color.view;
    colorAttachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colorAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    colorAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colorAttachment.clearValue.color = {{0.0f, 0.0f, 1.0f, 1.0f}};
    VkRenderingAttachmentInfo depthAttachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depthAttachment.imageView = depth.view;
    depthAttachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    depthAttachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depthAttachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depthAttachment.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &colorAttachment;
    rendering.pDepthAttachment = &depthAttachment;
    rendering.pStencilAttachment = &depthAttachment;
    vkCmdBeginRendering(cmd, &rendering);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    setViewportAndScissor(cmd, extent);
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer.buffer, &offset);
    const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    const float green[4] = {0.0f, 1.0f, 0.0f, 1.0f};
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(red), red);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(green), green);
    vkCmdDraw(cmd, 3, 1, 3, 0);  // behind the red one: fails the depth test everywhere
    vkCmdEndRendering(cmd);
  });

  const std::vector<float> pixels =
      readImageRGBA32F(ctx(), commandPool(), color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  std::vector<float> expected;
  for (uint32_t i = 0; i < extent.width * extent.height; ++i)
    expected.insert(expected.end(), {1.0f, 0.0f, 0.0f, 1.0f});
  EXPECT_EQ(pixels, expected);
  if (pixels != expected && pixels.size() == expected.size())
    spec::testing::writeTestImage("color", extent.width, extent.height, pixels.data());

  const std::vector<uint8_t> depthBytes =
      readImage(ctx(), commandPool(), depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, 0,
                VK_IMAGE_ASPECT_DEPTH_BIT);
  std::vector<float> depths(depthBytes.size() / sizeof(float));
  std::memcpy(depths.data(), depthBytes.data(), depthBytes.size());
  EXPECT_EQ(depths, std::vector<float>(extent.width * extent.height, 0.5f));
  const std::vector<uint8_t> stencil =
      readImage(ctx(), commandPool(), depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, 0,
                VK_IMAGE_ASPECT_STENCIL_BIT);
  EXPECT_EQ(stencil, std::vector<uint8_t>(extent.width * extent.height, 5));

  vkDestroyPipeline(device(), pipeline, nullptr);
  vkDestroyPipelineLayout(device(), layout, nullptr);
  vkDestroyShaderModule(device(), fragment, nullptr);
  vkDestroyShaderModule(device(), vertex, nullptr);
  destroyBuffer(device(), vertexBuffer);
  destroyImage(device(), depth);
  destroyImage(device(), color);
}

TEST_F(GraphicsTest, UnworkableDescriptionsAreClearErrors) {
  VkPipelineLayout layout = createPipelineLayout(device(), {});
  VkShaderModule vertex = createShaderModule(device(), spv_gpu_test_position_vert);
  GraphicsPipelineDesc desc;
  desc.colorFormats = {kColorFormat};
  EXPECT_THROW(createGraphicsPipeline(device(), layout, desc), spec::Error);  // no vertex shader
  desc.vertexShader = vertex;
  desc.colorFormats.clear();
  EXPECT_THROW(createGraphicsPipeline(device(), layout, desc), spec::Error);  // no attachment
  desc.colorFormats = {kColorFormat};
  desc.vertexAttributes = {{0, 1, VK_FORMAT_R32G32B32_SFLOAT, 0}};  // binding 1 not described
  EXPECT_THROW(createGraphicsPipeline(device(), layout, desc), spec::Error);
  vkDestroyShaderModule(device(), vertex, nullptr);
  vkDestroyPipelineLayout(device(), layout, nullptr);
}

}  // namespace
}  // namespace spec::gpu

#include "samples/integration/host_frames.h"

namespace spec::integration {
namespace {

constexpr uint64_t kFenceTimeout = 120'000'000'000ull;  // 2 minutes: lavapipe is slow, not hung

VkImageMemoryBarrier2 imageBarrier(const HostImage& image, VkPipelineStageFlags2 srcStage,
                                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                                   VkAccessFlags2 dstAccess, VkImageLayout oldLayout,
                                   VkImageLayout newLayout) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = oldLayout;
  barrier.newLayout = newLayout;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image.image;
  barrier.subresourceRange = {image.aspect, 0, 1, 0, image.layers};
  return barrier;
}

void recordBarriers(VkCommandBuffer cmd, const VkImageMemoryBarrier2* barriers, uint32_t count) {
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = count;
  dependency.pImageMemoryBarriers = barriers;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

void createSlot(const HostVulkan& vk, const HostForward& forward, const HostShadowPass& shadows,
                HostFrames& frames, uint32_t shadowLayers, FrameSlot& slot) {
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = frames.pool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  check(vkAllocateCommandBuffers(vk.device, &allocate, &slot.cmd), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check(vkCreateFence(vk.device, &fence, nullptr, &slot.fence), "vkCreateFence");

  slot.uniforms = createHostBuffer(vk, sizeof(HostFrameUniforms),
                                   VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, false);
  VkDescriptorSetAllocateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  setInfo.descriptorPool = frames.descriptorPool;
  setInfo.descriptorSetCount = 1;
  setInfo.pSetLayouts = &forward.setLayout;
  check(vkAllocateDescriptorSets(vk.device, &setInfo, &slot.set), "vkAllocateDescriptorSets");
  // Written every frame by the shadow pass, read by the forward pass and the module.
  slot.shadow = createHostImage(
      vk, {kHostShadowResolution, kHostShadowResolution}, kHostShadowFormat,
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT,
      VK_IMAGE_ASPECT_DEPTH_BIT, shadowLayers);
  for (uint32_t layer = 0; layer < shadowLayers; ++layer)
    slot.shadowLayers.push_back(createLayerView(vk.device, slot.shadow, layer));

  const VkDescriptorBufferInfo bufferInfo{slot.uniforms.buffer, 0, VK_WHOLE_SIZE};
  const VkDescriptorImageInfo shadowInfo{shadows.compareSampler, slot.shadow.view,
                                         VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet writes[2] = {{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET},
                                    {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = slot.set;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  writes[0].pBufferInfo = &bufferInfo;
  writes[1].dstSet = slot.set;
  writes[1].dstBinding = 1;
  writes[1].descriptorCount = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[1].pImageInfo = &shadowInfo;
  vkUpdateDescriptorSets(vk.device, 2, writes, 0, nullptr);

  // Colour: drawn by the host, blended onto by the module, copied out.
  slot.color = createHostImage(
      vk, frames.extent, kHostColorFormat,
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
  // Depth: written by the host, sampled by the module as its reflector mask.
  slot.depth = createHostImage(vk, frames.extent, kHostDepthFormat,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                   VK_IMAGE_USAGE_SAMPLED_BIT,
                               VK_IMAGE_ASPECT_DEPTH_BIT);
  slot.readback = createHostBuffer(
      vk, VkDeviceSize(frames.extent.width) * frames.extent.height * 4 * sizeof(uint16_t),
      VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
}

}  // namespace

HostFrames createHostFrames(const HostVulkan& vk, const HostForward& forward,
                            const HostShadowPass& shadows, uint32_t slotCount, VkExtent2D extent,
                            uint32_t shadowLayers) {
  HostFrames frames;
  frames.extent = extent;
  try {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = vk.queueFamily;
    check(vkCreateCommandPool(vk.device, &poolInfo, nullptr, &frames.pool), "vkCreateCommandPool");
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slotCount},
                                           {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, slotCount}};
    VkDescriptorPoolCreateInfo descriptorInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    descriptorInfo.maxSets = slotCount;
    descriptorInfo.poolSizeCount = 2;
    descriptorInfo.pPoolSizes = sizes;
    check(vkCreateDescriptorPool(vk.device, &descriptorInfo, nullptr, &frames.descriptorPool),
          "vkCreateDescriptorPool");
    frames.slots.resize(slotCount);
    for (FrameSlot& slot : frames.slots) createSlot(vk, forward, shadows, frames, shadowLayers, slot);
  } catch (...) {
    destroyHostFrames(vk, frames);
    throw;
  }
  return frames;
}

void waitForSlot(VkDevice device, FrameSlot& slot) {
  if (!slot.inFlight) return;
  check(vkWaitForFences(device, 1, &slot.fence, VK_TRUE, kFenceTimeout), "vkWaitForFences");
  check(vkResetFences(device, 1, &slot.fence), "vkResetFences");
  slot.inFlight = false;
}

void destroyHostFrames(const HostVulkan& vk, HostFrames& frames) {
  for (FrameSlot& slot : frames.slots) {
    if (slot.fence) waitForSlot(vk.device, slot);
    if (slot.fence) vkDestroyFence(vk.device, slot.fence, nullptr);
    destroyHostBuffer(vk.device, slot.uniforms);
    destroyHostBuffer(vk.device, slot.readback);
    destroyHostImage(vk.device, slot.color);
    destroyHostImage(vk.device, slot.depth);
    for (VkImageView view : slot.shadowLayers) vkDestroyImageView(vk.device, view, nullptr);
    destroyHostImage(vk.device, slot.shadow);
  }
  // Destroying the pools frees their command buffers and descriptor sets.
  if (frames.descriptorPool) vkDestroyDescriptorPool(vk.device, frames.descriptorPool, nullptr);
  if (frames.pool) vkDestroyCommandPool(vk.device, frames.pool, nullptr);
  frames = HostFrames{};
}

void recordTargetsToAttachments(VkCommandBuffer cmd, const FrameSlot& slot) {
  // The slot's last frame read colour with a copy, depth and shadows in
  // fragment shaders (its fence has signalled since); these barriers order
  // this frame's writes after those reads.
  const VkImageMemoryBarrier2 barriers[3] = {
      imageBarrier(slot.color, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      imageBarrier(slot.depth, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                       VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL),
      imageBarrier(slot.shadow, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                       VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
  recordBarriers(cmd, barriers, 3);
}

void recordShadowsToReaders(VkCommandBuffer cmd, const FrameSlot& slot) {
  const VkImageMemoryBarrier2 barrier = imageBarrier(
      slot.shadow, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
  recordBarriers(cmd, &barrier, 1);
}

void recordTargetsToModule(VkCommandBuffer cmd, const FrameSlot& slot) {
  const VkImageMemoryBarrier2 barriers[2] = {
      imageBarrier(slot.color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                   VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      imageBarrier(slot.depth,
                   VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                       VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                   VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL)};
  recordBarriers(cmd, barriers, 2);
}

void recordColorReadback(VkCommandBuffer cmd, const FrameSlot& slot, VkExtent2D extent) {
  const VkImageMemoryBarrier2 toCopy = imageBarrier(
      slot.color, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
      VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  recordBarriers(cmd, &toCopy, 1);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, slot.color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         slot.readback.buffer, 1, &region);
  VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = slot.readback.buffer;
  toHost.size = VK_WHOLE_SIZE;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.bufferMemoryBarrierCount = 1;
  dependency.pBufferMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

}  // namespace spec::integration

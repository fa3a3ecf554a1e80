#include "samples/integration/host_engine.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <glm/gtc/packing.hpp>

#include "engine/scene/camera.h"
#include "samples/integration/host_reflections.h"
#include "samples/integration/moving_scene.h"

namespace spec::integration {
namespace {

void checkOptions(const HostOptions& options) {
  if (options.width == 0 || options.height == 0 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("host size " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + ": not within 1..8192");
  if (options.frames == 0) throw std::invalid_argument("host frames: 0, draw at least one");
  if (options.framesInFlight == 0 || options.framesInFlight > 8)
    throw std::invalid_argument("host frames in flight " + std::to_string(options.framesInFlight) +
                                ": not within 1..8");
}

// One shadow layer per light, in light order.
std::vector<glm::mat4> shadowMatrices(const scene::Scene& scene, std::vector<float>& texelSizes) {
  std::vector<glm::mat4> matrices;
  texelSizes.clear();
  for (const scene::Light& light : scene.lights) {
    if (light.type != scene::LightType::Directional)
      throw std::runtime_error("host: light '" + light.name + "': only directional lights cast shadows here");
    texelSizes.push_back(0.0f);
    matrices.push_back(directionalShadowMatrix(light.direction, texelSizes.back()));
  }
  return matrices;
}

HostFrameUniforms frameUniforms(const scene::Scene& scene, VkExtent2D extent,
                                const std::vector<glm::mat4>& shadows,
                                const std::vector<float>& texelSizes) {
  const scene::Camera& camera = scene.cameras.at(0);
  HostFrameUniforms u{};
  u.viewProjection = scene::projectionMatrix(camera, float(extent.width) / float(extent.height)) *
                     scene::viewMatrix(camera);
  u.eye = glm::vec4(camera.eye, 1.0f);
  for (const scene::Light& light : scene.lights) {
    if (light.type == scene::LightType::Spot) throw std::runtime_error("host: no spot lights");
    if (u.lightCount.x == kMaxHostLights) throw std::runtime_error("host: too many lights");
    HostLight& l = u.lights[u.lightCount.x++];
    l.positionKind = glm::vec4(light.position, light.type == scene::LightType::Point ? 0.0f : 1.0f);
    l.directionRange = glm::vec4(glm::normalize(light.direction), light.range);
    l.colorIntensity = glm::vec4(light.color, light.intensity);
    const uint32_t layer = u.lightCount.x - 1;
    l.shadowMatrix = shadows.at(layer);
    l.shadow = glm::vec4(float(layer), texelSizes.at(layer), 1.0f, 0.0f);
  }
  return u;
}

std::vector<HostDraw> frameDraws(const scene::Scene& scene) {
  std::vector<HostDraw> draws;
  for (const scene::Instance& instance : scene.instances) {
    const scene::Material& material = scene.materials.at(instance.material);
    draws.push_back({instance.mesh, instance.transform, material.baseColorFactor,
                     material.metallic, material.roughness});
  }
  return draws;
}

KeptFrame readFrame(const FrameSlot& slot, VkExtent2D extent) {
  KeptFrame kept;
  kept.frame = slot.frame;
  kept.width = extent.width;
  kept.height = extent.height;
  const auto* halves = static_cast<const uint16_t*>(slot.readback.mapped);
  kept.pixels.resize(size_t(extent.width) * extent.height);
  for (size_t i = 0; i < kept.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c) kept.pixels[i][c] = glm::unpackHalf1x16(halves[4 * i + c]);
  return kept;
}

void submit(const HostVulkan& vk, FrameSlot& slot) {
  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = slot.cmd;
  VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  info.commandBufferInfoCount = 1;
  info.pCommandBufferInfos = &cmdInfo;
  check(vkQueueSubmit2(vk.queue, 1, &info, slot.fence), "vkQueueSubmit2");
  slot.inFlight = true;
}

void renderFrames(const HostVulkan& vk, const HostOptions& options, MessageLog& log,
                  HostRun& run) {
  const VkExtent2D extent{options.width, options.height};
  HostGeometry geometry =
      uploadHostGeometry(vk, movingScene(0), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  OnExit destroyGeometry([&] { destroyHostGeometry(vk.device, geometry); });
  HostForward forward = createHostForward(vk.device, kHostColorFormat, kHostDepthFormat);
  OnExit destroyForward([&] { destroyHostForward(vk.device, forward); });
  HostShadowPass shadowPass = createHostShadowPass(vk.device);
  OnExit destroyShadowPass([&] { destroyHostShadowPass(vk.device, shadowPass); });
  const uint32_t lightCount = uint32_t(movingScene(0).lights.size());
  HostFrames frames =
      createHostFrames(vk, forward, shadowPass, options.framesInFlight, extent, lightCount);
  OnExit destroyFrames([&] { destroyHostFrames(vk, frames); });
  HostReflections reflections;
  if (options.reflections)
    reflections = createHostReflections(vk, geometry, options.framesInFlight, log,
                                        options.moduleGetInstanceProcAddr,
                                        options.moduleGetDeviceProcAddr);
  // The module's objects go first, once the GPU is done with every frame.
  OnExit destroyReflections([&] {
    vkDeviceWaitIdle(vk.device);
    destroyHostReflections(reflections);
  });

  const auto keep = [&](uint32_t frame) {
    return std::find(options.keep.begin(), options.keep.end(), frame) != options.keep.end();
  };
  const auto finish = [&](FrameSlot& slot) {
    const bool wasInFlight = slot.inFlight;
    waitForSlot(vk.device, slot);
    if (wasInFlight && keep(slot.frame)) run.frames.push_back(readFrame(slot, extent));
  };
  const auto start = std::chrono::steady_clock::now();
  for (uint32_t frame = 0; frame < options.frames; ++frame) {
    const uint32_t slotIndex = frame % options.framesInFlight;
    FrameSlot& slot = frames.slots[slotIndex];
    finish(slot);  // the slot's last frame is done: its resources may be rewritten
    const scene::Scene scene = movingScene(options.still ? 0 : frame);
    std::vector<float> texelSizes;
    const std::vector<glm::mat4> shadows = shadowMatrices(scene, texelSizes);
    const HostFrameUniforms uniforms = frameUniforms(scene, extent, shadows, texelSizes);
    std::memcpy(slot.uniforms.mapped, &uniforms, sizeof(uniforms));

    check(vkResetCommandBuffer(slot.cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(slot.cmd, &begin), "vkBeginCommandBuffer");
    recordTargetsToAttachments(slot.cmd, slot);
    recordHostShadows(slot.cmd, shadowPass, geometry, scene, shadows, slot.shadowLayers);
    recordShadowsToReaders(slot.cmd, slot);
    recordHostForward(slot.cmd, forward, slot.set, geometry, frameDraws(scene), slot.color.view,
                      slot.depth.view, extent);
    recordTargetsToModule(slot.cmd, slot);
    if (options.reflections)
      recordHostReflections(slot.cmd, reflections, scene, slot, slotIndex, extent, shadows,
                            texelSizes);
    recordColorReadback(slot.cmd, slot, extent);
    check(vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer");
    slot.frame = frame;
    submit(vk, slot);
  }
  // The last frames still in flight, oldest first.
  for (uint32_t i = 0; i < options.framesInFlight; ++i)
    finish(frames.slots[(options.frames + i) % options.framesInFlight]);
  run.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

HostRun runHost(const HostOptions& options) {
  checkOptions(options);
  MessageLog log;  // outlives the instance: leak reports arrive at vkDestroyDevice
  HostRun run;
  {
    HostVulkan vk;
    OnExit destroyVulkan([&] { destroyHostVulkan(vk); });
    createHostInstance(vk, options.validation, log);
    createHostDevice(vk, options.reflections ? reflectionDeviceFilter(vk.instance)
                                             : DeviceFilter(hostOwnFeatures));
    run.deviceName = vk.properties.deviceName;
    renderFrames(vk, options, log, run);
  }
  std::lock_guard lock(log.mutex);
  run.messages = log.messages;
  return run;
}

}  // namespace spec::integration

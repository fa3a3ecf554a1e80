// The host side of the integration contract (README.md beside this file).
// Everything in the first half is the host engine's own Vulkan code, written
// with raw calls as an engine that never heard of this module would write it;
// the second half hands those handles to the module and records its passes
// into the host's command buffer.
#include "samples/integration/host_integration.h"

#include <cstdio>
#include <cstring>
#include <mutex>

#include <vulkan/vulkan.h>

#include "engine/base/error.h"
#include "engine/gpu/context.h"
#include "engine/gpu/scope_exit.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/renderer.h"
#include "reflection/envmap/reflector_setup.h"
#include "reflection/passes/exact_reflections.h"

namespace spec::integration {
namespace {

// ---------------------------------------------------------------------------
// The host's own Vulkan: instance, messenger, device, queue.

void check(VkResult result, const char* call) {
  if (result != VK_SUCCESS) fail(call, "failed with VkResult " + std::to_string(int(result)));
}

// The host's messenger keeps every warning and error; the layer may call it
// from any thread that makes a Vulkan call.
struct MessageLog {
  std::mutex mutex;
  std::vector<std::string> messages;
};

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  std::string text = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error: "
                                                                                 : "warning: ";
  text += data->pMessageIdName ? data->pMessageIdName : "(no id)";
  text += ": ";
  text += data->pMessage ? data->pMessage : "";
  std::fprintf(stderr, "[host vulkan] %s\n", text.c_str());
  auto* log = static_cast<MessageLog*>(user);
  std::lock_guard lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;
}

struct HostVulkan {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
};

void createInstance(HostVulkan& vk, bool validation, MessageLog& log) {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "host engine";
  app.apiVersion = VK_API_VERSION_1_3;  // the module needs 1.3 core

  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* extensions[] = {VK_EXT_DEBUG_UTILS_EXTENSION_NAME,
                              VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME};
  // Synchronization validation too, so a wrong barrier between host and
  // module passes is a message rather than a flicker.
  const VkValidationFeatureEnableEXT syncValidation =
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = &syncValidation;
  VkDebugUtilsMessengerCreateInfoEXT messenger{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger.pfnUserCallback = onValidationMessage;
  messenger.pUserData = &log;
  features.pNext = &messenger;  // chained: covers vkCreateInstance/vkDestroyInstance too

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  if (validation) {
    info.pNext = &features;
    info.enabledLayerCount = 1;
    info.ppEnabledLayerNames = &layer;
    info.enabledExtensionCount = 2;
    info.ppEnabledExtensionNames = extensions;
  }
  check(vkCreateInstance(&info, nullptr, &vk.instance),
        validation ? "vkCreateInstance (with VK_LAYER_KHRONOS_validation)" : "vkCreateInstance");
  if (!validation) return;
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(vk.instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) fail("vkCreateDebugUtilsMessengerEXT", "not available");
  check(create(vk.instance, &messenger, nullptr, &vk.messenger), "vkCreateDebugUtilsMessengerEXT");
}

// The module's needs (engine/gpu/device_selection.h): Vulkan 1.3 with
// dynamicRendering, synchronization2, maintenance4, vertex- and fragment-stage
// stores, multiDrawIndirect, drawIndirectFirstInstance, one graphics+compute queue.
bool fitsModule(VkPhysicalDevice device, uint32_t& queueFamily) {
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) return false;
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v13};
  vkGetPhysicalDeviceFeatures2(device, &features);
  const VkPhysicalDeviceFeatures& core = features.features;
  if (!v13.dynamicRendering || !v13.synchronization2 || !v13.maintenance4 ||
      !core.vertexPipelineStoresAndAtomics || !core.fragmentStoresAndAtomics ||
      !core.multiDrawIndirect || !core.drawIndirectFirstInstance)
    return false;
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) ==
        (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) {
      queueFamily = i;
      return true;
    }
  }
  return false;
}

void createDevice(HostVulkan& vk) {
  uint32_t count = 0;
  check(vkEnumeratePhysicalDevices(vk.instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  check(vkEnumeratePhysicalDevices(vk.instance, &count, devices.data()),
        "vkEnumeratePhysicalDevices");
  for (VkPhysicalDevice device : devices) {
    if (fitsModule(device, vk.queueFamily)) {
      vk.physicalDevice = device;
      break;
    }
  }
  if (!vk.physicalDevice)
    fail("Vulkan", "no device with Vulkan 1.3 and the features the reflection module needs (" +
                       std::to_string(count) + " devices)");

  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  v13.dynamicRendering = VK_TRUE;
  v13.synchronization2 = VK_TRUE;
  v13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v13};
  features.features.vertexPipelineStoresAndAtomics = VK_TRUE;
  features.features.fragmentStoresAndAtomics = VK_TRUE;
  features.features.multiDrawIndirect = VK_TRUE;
  features.features.drawIndirectFirstInstance = VK_TRUE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueFamilyIndex = vk.queueFamily;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  check(vkCreateDevice(vk.physicalDevice, &info, nullptr, &vk.device), "vkCreateDevice");
  vkGetDeviceQueue(vk.device, vk.queueFamily, 0, &vk.queue);
}

void destroyHostVulkan(HostVulkan& vk) {
  if (vk.device) vkDestroyDevice(vk.device, nullptr);  // the layer reports leaks here
  if (vk.messenger) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(vk.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(vk.instance, vk.messenger, nullptr);
  }
  if (vk.instance) vkDestroyInstance(vk.instance, nullptr);
  vk = HostVulkan{};
}

// ---------------------------------------------------------------------------
// The host's own readback buffer: colour (RGBA32F) then instance ids (R32_UINT).

struct HostReadback {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize idOffset = 0;
};

HostReadback createReadback(const HostVulkan& vk, VkExtent2D extent) {
  const VkDeviceSize pixels = VkDeviceSize(extent.width) * extent.height;
  HostReadback readback;
  readback.idOffset = pixels * 4 * sizeof(float);
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = readback.idOffset + pixels * sizeof(uint32_t);
  info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  check(vkCreateBuffer(vk.device, &info, nullptr, &readback.buffer), "vkCreateBuffer");

  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(vk.device, readback.buffer, &requirements);
  VkPhysicalDeviceMemoryProperties memory;
  vkGetPhysicalDeviceMemoryProperties(vk.physicalDevice, &memory);
  const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = UINT32_MAX;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((requirements.memoryTypeBits & (1u << i)) &&
        (memory.memoryTypes[i].propertyFlags & wanted) == wanted) {
      allocate.memoryTypeIndex = i;
      break;
    }
  if (allocate.memoryTypeIndex == UINT32_MAX) {
    vkDestroyBuffer(vk.device, readback.buffer, nullptr);
    fail("readback buffer", "no host-visible memory type");
  }
  check(vkAllocateMemory(vk.device, &allocate, nullptr, &readback.memory), "vkAllocateMemory");
  check(vkBindBufferMemory(vk.device, readback.buffer, readback.memory, 0), "vkBindBufferMemory");
  check(vkMapMemory(vk.device, readback.memory, 0, VK_WHOLE_SIZE, 0, &readback.mapped),
        "vkMapMemory");
  return readback;
}

void destroyReadback(VkDevice device, HostReadback& readback) {
  if (readback.buffer) vkDestroyBuffer(device, readback.buffer, nullptr);
  if (readback.memory) vkFreeMemory(device, readback.memory, nullptr);  // unmaps too
  readback = HostReadback{};
}

// After the module's hook the targets are in the uses `targets` records (the
// frame_targets.h contract). The host moves them to TRANSFER_SRC, copies, and
// records the new use there, since the next recordFrame starts from it.
void recordReadback(VkCommandBuffer cmd, render::FrameTargets& targets,
                    const HostReadback& readback) {
  VkImageMemoryBarrier2 toCopy[2];
  const gpu::Image* images[2] = {&targets.color, &targets.instanceId};
  const gpu::ImageUse uses[2] = {targets.colorUse, targets.instanceIdUse};
  for (int i = 0; i < 2; ++i) {
    toCopy[i] = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    toCopy[i].srcStageMask = uses[i].stage;
    toCopy[i].srcAccessMask = uses[i].access;
    toCopy[i].dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toCopy[i].dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    toCopy[i].oldLayout = uses[i].layout;
    toCopy[i].newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    toCopy[i].srcQueueFamilyIndex = toCopy[i].dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toCopy[i].image = images[i]->image;
    toCopy[i].subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  }
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 2;
  dependency.pImageMemoryBarriers = toCopy;
  vkCmdPipelineBarrier2(cmd, &dependency);
  targets.colorUse = targets.instanceIdUse = gpu::image_use::TransferSource;

  for (int i = 0; i < 2; ++i) {
    VkBufferImageCopy region{};
    region.bufferOffset = i == 0 ? 0 : readback.idOffset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {targets.extent.width, targets.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, images[i]->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback.buffer, 1, &region);
  }

  VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = readback.buffer;
  toHost.size = VK_WHOLE_SIZE;
  VkDependencyInfo hostDependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  hostDependency.bufferMemoryBarrierCount = 1;
  hostDependency.pBufferMemoryBarriers = &toHost;
  vkCmdPipelineBarrier2(cmd, &hostDependency);
}

// ---------------------------------------------------------------------------
// The module on the host's device, recorded into the host's frame.

HostFrame renderFrame(const HostVulkan& vk, const scene::Scene& scene,
                      const scene::Camera& camera, const HostOptions& options) {
  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = vk.queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(vk.device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
  gpu::ScopeExit destroyPool([&] { vkDestroyCommandPool(vk.device, pool, nullptr); });

  // The module borrows the handles; destroyContext would leave them alone.
  const gpu::Context ctx = gpu::wrapExternalContext(vk.instance, vk.physicalDevice, vk.device,
                                                    vk.queue, vk.queueFamily);

  // Setup: the module allocates its buffers and images on the host's device and
  // uploads through the host's pool and queue (each upload waits on its own fence).
  render::GpuScene gpuScene = render::uploadScene(ctx, pool, scene);
  gpu::ScopeExit destroyScene([&] { render::destroyGpuScene(vk.device, gpuScene); });
  render::Renderer renderer =
      render::createRenderer(ctx, pool, gpuScene, options.width, options.height);
  gpu::ScopeExit destroyRenderer([&] { render::destroyRenderer(vk.device, renderer); });
  reflection::ExactReflections exact = reflection::createExactReflections(
      ctx, pool, renderer, scene, reflection::defaultReflectorSetups(scene), {},
      /*keepResults=*/false);
  gpu::ScopeExit destroyExact([&] { reflection::destroyExactReflections(vk.device, exact); });

  HostReadback readback = createReadback(vk, renderer.targets.extent);
  gpu::ScopeExit destroyHostReadback([&] { destroyReadback(vk.device, readback); });
  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  check(vkCreateFence(vk.device, &fenceInfo, nullptr, &fence), "vkCreateFence");
  gpu::ScopeExit destroyFence([&] { vkDestroyFence(vk.device, fence, nullptr); });
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(vk.device, &allocate, &cmd), "vkAllocateCommandBuffers");

  // The frame: CPU part first (on-screen test, solver parameters), then the
  // renderer's shadow and forward passes with the exact method as its hook,
  // then the host's own readback, all in the host's command buffer.
  reflection::prepareExactReflections(exact, camera);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  const render::FrameHook hooks[] = {
      [&](VkCommandBuffer frameCmd, const render::FrameTargets& targets) {
        reflection::recordExactReflections(frameCmd, exact, targets);
      }};
  render::recordFrame(cmd, renderer, camera, hooks);
  recordReadback(cmd, renderer.targets, readback);
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmdInfo.commandBuffer = cmd;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmdInfo;
  check(vkQueueSubmit2(vk.queue, 1, &submit, fence), "vkQueueSubmit2");
  check(vkWaitForFences(vk.device, 1, &fence, VK_TRUE, 120'000'000'000ull), "vkWaitForFences");

  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = readback.memory;
  range.size = VK_WHOLE_SIZE;
  check(vkInvalidateMappedMemoryRanges(vk.device, 1, &range), "vkInvalidateMappedMemoryRanges");
  HostFrame frame;
  frame.deviceName = ctx.properties.deviceName;
  frame.image = image::ImageRGBA(options.width, options.height);
  std::memcpy(frame.image.pixels.data(), readback.mapped,
              frame.image.pixels.size() * sizeof(glm::vec4));
  frame.instanceIds.resize(frame.image.pixels.size());
  std::memcpy(frame.instanceIds.data(), static_cast<const char*>(readback.mapped) + readback.idOffset,
              frame.instanceIds.size() * sizeof(uint32_t));
  frame.passTimes = render::readPassTimes(vk.device, renderer);
  for (gpu::PassTime& time : reflection::readExactPassTimes(vk.device, exact))
    frame.passTimes.push_back(std::move(time));
  return frame;  // reverse order: fence, readback, module objects, then the pool
}

}  // namespace

HostFrame renderInHostEngine(const scene::Scene& scene, const scene::Camera& camera,
                             const HostOptions& options) {
  MessageLog log;  // outlives the instance: leak reports arrive at vkDestroyDevice
  HostFrame frame;
  {
    HostVulkan vk;
    gpu::ScopeExit destroyVulkan([&] { destroyHostVulkan(vk); });
    createInstance(vk, options.validation, log);
    createDevice(vk);
    frame = renderFrame(vk, scene, camera, options);
  }
  std::lock_guard lock(log.mutex);
  frame.validationMessages = log.messages;
  return frame;
}

}  // namespace spec::integration

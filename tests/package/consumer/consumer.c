/* A host outside the repository, in C, against the installed package only:
 * it creates its own Vulkan 1.3 device from the module's requirements, the
 * module's context on it, one mesh and one sphere reflector, and records and
 * submits one frame. Exit 0 when every call succeeded, the reflector was
 * solved and the validation layer (when installed) said nothing. */
#include <stdio.h>
#include <string.h>

#include <specular/reflections.h>

#define SIZE 32
static int failures = 0;

#define CHECK_VK(call)                                                      \
  do {                                                                      \
    VkResult r_ = (call);                                                   \
    if (r_ != VK_SUCCESS) {                                                 \
      fprintf(stderr, "consumer: %s failed (VkResult %d)\n", #call, r_);    \
      return 1;                                                             \
    }                                                                       \
  } while (0)
#define CHECK_SPECULAR(call)                                                \
  do {                                                                      \
    SpecularResult r_ = (call);                                             \
    if (r_ != SPECULAR_SUCCESS) {                                           \
      fprintf(stderr, "consumer: %s: %s\n", #call, specularResultName(r_)); \
      return 1;                                                             \
    }                                                                       \
  } while (0)

static VKAPI_ATTR VkBool32 VKAPI_CALL onValidation(VkDebugUtilsMessageSeverityFlagBitsEXT s,
                                                   VkDebugUtilsMessageTypeFlagsEXT t,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* d,
                                                   void* u) {
  (void)s, (void)t, (void)u;
  fprintf(stderr, "consumer: validation: %s\n", d->pMessage);
  ++failures;
  return VK_FALSE;
}

static void onLog(SpecularLogLevel level, const char* message, void* user) {
  (void)user;
  fprintf(stderr, "consumer: module: %s\n", message);
  if (level != SPECULAR_LOG_INFO) ++failures;
}

static VkPhysicalDeviceMemoryProperties memoryProperties;
static VkDevice device;

/* Host-visible memory for everything: a test of the interface, not of speed. */
static VkDeviceMemory bind(VkMemoryRequirements req, VkMemoryPropertyFlags flags) {
  VkMemoryAllocateInfo info = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, NULL, req.size, 0};
  VkDeviceMemory memory = VK_NULL_HANDLE;
  for (; info.memoryTypeIndex < memoryProperties.memoryTypeCount; ++info.memoryTypeIndex)
    if ((req.memoryTypeBits >> info.memoryTypeIndex & 1) &&
        (memoryProperties.memoryTypes[info.memoryTypeIndex].propertyFlags & flags) == flags)
      break;
  if (vkAllocateMemory(device, &info, NULL, &memory) != VK_SUCCESS) return VK_NULL_HANDLE;
  return memory;
}

static VkImageMemoryBarrier2 barrier(VkImage image, VkImageAspectFlags aspect,
                                     VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                                     VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                                     VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier2 b = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage, b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage, b.dstAccessMask = dstAccess;
  b.oldLayout = from, b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = (VkImageSubresourceRange){aspect, 0, 1, 0, 1};
  return b;
}

int main(void) {
  const uint32_t version = specularGetVersion();
  printf("consumer: specular %u.%u.%u\n", SPECULAR_VERSION_MAJOR(version),
         SPECULAR_VERSION_MINOR(version), SPECULAR_VERSION_PATCH(version));
  if (SPECULAR_VERSION_MAJOR(version) != SPECULAR_VERSION_MAJOR(SPECULAR_HEADER_VERSION)) return 1;

  /* The host's instance, with the validation layer when it is installed. */
  uint32_t layerCount = 0;
  vkEnumerateInstanceLayerProperties(&layerCount, NULL);
  VkLayerProperties layers[64];
  if (layerCount > 64) layerCount = 64;
  vkEnumerateInstanceLayerProperties(&layerCount, layers);
  int validate = 0;
  for (uint32_t i = 0; i < layerCount; ++i)
    validate |= strcmp(layers[i].layerName, "VK_LAYER_KHRONOS_validation") == 0;
  const char* layer = "VK_LAYER_KHRONOS_validation";
  const char* debugUtils = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
  VkDebugUtilsMessengerCreateInfoEXT messenger = {
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT;
  messenger.pfnUserCallback = onValidation;
  VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instanceInfo = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instanceInfo.pApplicationInfo = &app;
  if (validate) {
    instanceInfo.pNext = &messenger; /* covers the whole instance's life */
    instanceInfo.enabledLayerCount = 1, instanceInfo.ppEnabledLayerNames = &layer;
    instanceInfo.enabledExtensionCount = 1, instanceInfo.ppEnabledExtensionNames = &debugUtils;
  }
  VkInstance instance;
  CHECK_VK(vkCreateInstance(&instanceInfo, NULL, &instance));

  /* The first device the module accepts, asked before the device exists. */
  uint32_t count = 8;
  VkPhysicalDevice physicalDevices[8];
  vkEnumeratePhysicalDevices(instance, &count, physicalDevices);
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  for (uint32_t i = 0; i < count && !physical; ++i) {
    SpecularRequirements req = {SPECULAR_STRUCT_TYPE_REQUIREMENTS, sizeof req};
    req.colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
    req.maskDepthFormat = VK_FORMAT_D32_SFLOAT;
    CHECK_SPECULAR(specularQueryRequirements(instance, physicalDevices[i], vkGetInstanceProcAddr, &req));
    if (req.supported) physical = physicalDevices[i];
    else printf("consumer: device %u: %s\n", i, req.reason);
  }
  if (!physical) return 1;
  vkGetPhysicalDeviceMemoryProperties(physical, &memoryProperties);
  uint32_t family = 0, familyCount = 8;
  VkQueueFamilyProperties families[8];
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, families);
  while (family < familyCount && (families[family].queueFlags & 3) != 3) ++family; /* graphics+compute */

  VkPhysicalDeviceVulkan13Features f13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features f12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &f13};
  VkPhysicalDeviceFeatures2 features = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
  CHECK_SPECULAR(specularEnableRequiredFeatures(&features.features, &f12, &f13));
  f13.dynamicRendering = f13.synchronization2 = VK_TRUE; /* the consumer's own clears */
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, NULL, 0, family, 1, &priority};
  VkDeviceCreateInfo deviceInfo = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  deviceInfo.queueCreateInfoCount = 1, deviceInfo.pQueueCreateInfos = &queueInfo;
  CHECK_VK(vkCreateDevice(physical, &deviceInfo, NULL, &device));
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);

  SpecularContextDesc contextDesc = {SPECULAR_STRUCT_TYPE_CONTEXT_DESC, sizeof contextDesc};
  contextDesc.headerVersion = SPECULAR_HEADER_VERSION;
  contextDesc.instance = instance, contextDesc.physicalDevice = physical;
  contextDesc.device = device, contextDesc.queueFamilyIndex = family;
  contextDesc.getInstanceProcAddr = vkGetInstanceProcAddr;
  contextDesc.getDeviceProcAddr = vkGetDeviceProcAddr;
  contextDesc.framesInFlight = 1;
  contextDesc.colorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  contextDesc.maskSource = SPECULAR_MASK_SOURCE_DEPTH;
  contextDesc.log = onLog;
  SpecularContext context;
  CHECK_SPECULAR(specularCreateContext(&contextDesc, &context));

  /* An octahedron: positions and normals (the same unit vectors), then indices. */
  static const float v[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const uint32_t tri[24] = {0, 2, 4, 4, 2, 1, 1, 2, 5, 5, 2, 0, 4, 3, 0, 1, 3, 4, 5, 3, 1, 0, 3, 5};
  VkBufferCreateInfo bufferInfo = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bufferInfo.size = sizeof v + sizeof tri;
  bufferInfo.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer;
  CHECK_VK(vkCreateBuffer(device, &bufferInfo, NULL, &buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device, buffer, &req);
  VkDeviceMemory bufferMemory = bind(req, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  CHECK_VK(vkBindBufferMemory(device, buffer, bufferMemory, 0));
  char* mapped;
  CHECK_VK(vkMapMemory(device, bufferMemory, 0, VK_WHOLE_SIZE, 0, (void**)&mapped));
  memcpy(mapped, v, sizeof v);
  memcpy(mapped + sizeof v, tri, sizeof tri);
  SpecularMeshDesc meshDesc = {SPECULAR_STRUCT_TYPE_MESH_DESC, sizeof meshDesc};
  meshDesc.vertexCount = 6;
  meshDesc.positions = (SpecularVertexStream){buffer, 0, 12, VK_FORMAT_R32G32B32_SFLOAT};
  meshDesc.normals = meshDesc.positions;
  meshDesc.indexBuffer = buffer, meshDesc.indexOffset = sizeof v;
  meshDesc.indexType = VK_INDEX_TYPE_UINT32, meshDesc.indexCount = 24;
  meshDesc.closed = VK_TRUE;
  SpecularMesh mesh;
  CHECK_SPECULAR(specularCreateMesh(context, &meshDesc, &mesh));
  SpecularReflectorShapeDesc shapeDesc = {SPECULAR_STRUCT_TYPE_REFLECTOR_SHAPE_DESC, sizeof shapeDesc};
  shapeDesc.kind = SPECULAR_REFLECTOR_SPHERE, shapeDesc.radii[0] = 1.0f;
  SpecularReflectorShape shape;
  CHECK_SPECULAR(specularCreateReflectorShape(context, &shapeDesc, &shape));

  /* Colour and depth targets, cleared by an empty dynamic-rendering pass. */
  VkImage images[2];
  VkDeviceMemory imageMemory[2];
  VkImageView views[2];
  const VkFormat formats[2] = {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_D32_SFLOAT};
  const VkImageUsageFlags usages[2] = {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
  const VkImageAspectFlags aspects[2] = {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT};
  for (int i = 0; i < 2; ++i) {
    VkImageCreateInfo imageInfo = {VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    imageInfo.imageType = VK_IMAGE_TYPE_2D, imageInfo.format = formats[i];
    imageInfo.extent = (VkExtent3D){SIZE, SIZE, 1};
    imageInfo.mipLevels = imageInfo.arrayLayers = 1;
    imageInfo.samples = VK_SAMPLE_COUNT_1_BIT, imageInfo.usage = usages[i];
    CHECK_VK(vkCreateImage(device, &imageInfo, NULL, &images[i]));
    vkGetImageMemoryRequirements(device, images[i], &req);
    imageMemory[i] = bind(req, 0);
    CHECK_VK(vkBindImageMemory(device, images[i], imageMemory[i], 0));
    VkImageViewCreateInfo viewInfo = {VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = images[i], viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D, viewInfo.format = formats[i];
    viewInfo.subresourceRange = (VkImageSubresourceRange){aspects[i], 0, 1, 0, 1};
    CHECK_VK(vkCreateImageView(device, &viewInfo, NULL, &views[i]));
  }
  VkCommandPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, NULL, 0, family};
  VkCommandPool pool;
  CHECK_VK(vkCreateCommandPool(device, &poolInfo, NULL, &pool));
  VkCommandBufferAllocateInfo cmdInfo = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, NULL, pool,
                                         VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
  VkCommandBuffer cmd;
  CHECK_VK(vkAllocateCommandBuffers(device, &cmdInfo, &cmd));
  VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  CHECK_VK(vkBeginCommandBuffer(cmd, &begin));
  VkImageMemoryBarrier2 toAttachments[2] = {
      barrier(images[0], aspects[0], 0, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      barrier(images[1], aspects[1], 0, 0, VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
  VkDependencyInfo dependency = {VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 2, dependency.pImageMemoryBarriers = toAttachments;
  vkCmdPipelineBarrier2(cmd, &dependency);
  VkRenderingAttachmentInfo color = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color.imageView = views[0], color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR, color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingAttachmentInfo depth = color;
  depth.imageView = views[1], depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.clearValue.depthStencil.depth = 1.0f;
  VkRenderingInfo rendering = {VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea.extent = (VkExtent2D){SIZE, SIZE}, rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1, rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  vkCmdEndRendering(cmd);
  VkImageMemoryBarrier2 toModule[2] = {
      barrier(images[0], aspects[0], VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
      barrier(images[1], aspects[1], VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
              VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL)};
  dependency.pImageMemoryBarriers = toModule;
  vkCmdPipelineBarrier2(cmd, &dependency);

  /* The frame: the octahedron as the mirror sphere's mesh at the origin, and
   * as an object beside it; the eye on +Z. Column-major matrices. */
  SpecularFrameDesc frame = {SPECULAR_STRUCT_TYPE_FRAME_DESC, sizeof frame};
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -5, 1};
  const float n = 0.1f, f = 100.0f; /* 90 degrees, Vulkan clip: y down, depth 0..1 */
  const float projection[16] = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, f / (n - f), -1, 0, 0, n * f / (n - f), 0};
  SpecularInstance object = {mesh};
  memcpy(object.objectToWorld, identity, sizeof identity);
  object.objectToWorld[0] = object.objectToWorld[5] = object.objectToWorld[10] = 0.3f;
  object.objectToWorld[12] = 1.8f;
  object.material.baseColor[0] = object.material.roughness = 1.0f;
  SpecularReflector mirror = {shape, mesh};
  memcpy(mirror.objectToWorld, identity, sizeof identity);
  mirror.material.baseColor[0] = mirror.material.baseColor[1] = mirror.material.baseColor[2] = 0.9f;
  mirror.material.metallic = 1.0f, mirror.instance = UINT32_MAX;
  SpecularLight sun = {{0, 0, 0}, SPECULAR_LIGHT_DIRECTIONAL, {0, -1, 0}, 0, {1, 1, 1}, 1.0f};
  frame.frameSlot = 0;
  memcpy(frame.view, view, sizeof view);
  memcpy(frame.projection, projection, sizeof projection);
  frame.extent = (VkExtent2D){SIZE, SIZE};
  frame.colorImage = images[0], frame.colorView = views[0];
  frame.maskView = views[1], frame.maskLayout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  frame.instances = &object, frame.instanceCount = 1;
  frame.reflectors = &mirror, frame.reflectorCount = 1;
  frame.lights = &sun, frame.lightCount = 1;
  SpecularFrameStats stats = {SPECULAR_STRUCT_TYPE_FRAME_STATS, sizeof stats};
  CHECK_SPECULAR(specularRecordFrame(context, cmd, &frame, &stats));
  CHECK_VK(vkEndCommandBuffer(cmd));
  VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1, submit.pCommandBuffers = &cmd;
  CHECK_VK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
  CHECK_VK(vkQueueWaitIdle(queue));
  printf("consumer: reflectors on screen %u, solved vertices %u\n", stats.reflectorsOnScreen,
         stats.solvedVertices);
  if (stats.reflectorsOnScreen != 1 || stats.solvedVertices != 6) ++failures;

  specularDestroyContext(context); /* its mesh and shape too */
  vkDestroyCommandPool(device, pool, NULL);
  for (int i = 0; i < 2; ++i) {
    vkDestroyImageView(device, views[i], NULL);
    vkDestroyImage(device, images[i], NULL);
    vkFreeMemory(device, imageMemory[i], NULL);
  }
  vkDestroyBuffer(device, buffer, NULL);
  vkFreeMemory(device, bufferMemory, NULL);
  vkDestroyDevice(device, NULL); /* the layer reports leaked objects here */
  vkDestroyInstance(instance, NULL);
  printf("consumer: %s\n", failures ? "FAILED" : "ok");
  return failures ? 1 : 0;
}

#include "engine/gpu/image.h"

#include <string>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/context.h"
#include "engine/gpu/memory.h"

namespace spec::gpu {
namespace {

bool hasStencil(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT_S8_UINT || format == VK_FORMAT_D24_UNORM_S8_UINT ||
         format == VK_FORMAT_D16_UNORM_S8_UINT || format == VK_FORMAT_S8_UINT;
}

bool isDepthFormat(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM ||
         format == VK_FORMAT_X8_D24_UNORM_PACK32 || hasStencil(format);
}

struct ImageShape {
  VkExtent2D extent;
  VkFormat format;
  VkImageUsageFlags usage;
  uint32_t layers;
  uint32_t mips;
  VkImageCreateFlags flags;
  VkImageViewType viewType;
  VkImageAspectFlags aspect;
};

Image createImage(const Context& ctx, const ImageShape& shape, const char* caller) {
  if (shape.extent.width == 0 || shape.extent.height == 0)
    fail(caller, "extent " + std::to_string(shape.extent.width) + "x" +
                     std::to_string(shape.extent.height) + " is empty");
  if (shape.mips == 0) fail(caller, "mip count is 0");

  VkImageFormatProperties limits;
  const VkResult supported = vkGetPhysicalDeviceImageFormatProperties(
      ctx.physicalDevice, shape.format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, shape.usage,
      shape.flags, &limits);
  if (supported == VK_ERROR_FORMAT_NOT_SUPPORTED)
    fail(caller, "format " + std::to_string(int(shape.format)) +
                     " is not supported with the requested usage on this device");
  VK_CHECK(supported);
  if (shape.extent.width > limits.maxExtent.width ||
      shape.extent.height > limits.maxExtent.height ||
      shape.mips > limits.maxMipLevels || shape.layers > limits.maxArrayLayers)
    fail(caller, "extent, mips or layers exceed the device's limits for this format");

  Image image;
  image.format = shape.format;
  image.extent = shape.extent;
  image.layers = shape.layers;
  image.mips = shape.mips;
  image.aspect = shape.aspect;

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.flags = shape.flags;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = shape.format;
  info.extent = {shape.extent.width, shape.extent.height, 1};
  info.mipLevels = shape.mips;
  info.arrayLayers = shape.layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = shape.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  const VkAllocationCallbacks* callbacks = ctx.allocationCallbacks;
  image.source.callbacks = callbacks;
  VK_CHECK(vkCreateImage(ctx.device, &info, callbacks, &image.image));
  try {
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(ctx.device, image.image, &requirements);
    const ResourceMemory memory =
        allocateResourceMemory(ctx, requirements, MemoryDomain::DeviceLocal, false);
    image.memory = memory.memory;
    image.source = memory.source;
    VK_CHECK(vkBindImageMemory(ctx.device, image.image, image.memory, memory.offset));
    image.view = createImageView(ctx.device, image.image, shape.viewType, shape.format,
                                 shape.aspect, 0, shape.layers, 0, shape.mips, callbacks);
    if (shape.aspect & VK_IMAGE_ASPECT_DEPTH_BIT)
      image.depthView = createImageView(ctx.device, image.image, shape.viewType, shape.format,
                                        VK_IMAGE_ASPECT_DEPTH_BIT, 0, shape.layers, 0, shape.mips,
                                        callbacks);
  } catch (...) {
    destroyImage(ctx.device, image);
    throw;
  }
  return image;
}

}  // namespace

Image createImage2D(const Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                    uint32_t mips) {
  if (isDepthFormat(format))
    fail("createImage2D", "depth formats go through createDepthStencilImage");
  usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  return createImage(ctx,
                     {extent, format, usage, 1, mips, 0, VK_IMAGE_VIEW_TYPE_2D,
                      VK_IMAGE_ASPECT_COLOR_BIT},
                     "createImage2D");
}

Image createDepthStencilImage(const Context& ctx, VkExtent2D extent, VkImageUsageFlags usage,
                              VkFormat format) {
  if (!isDepthFormat(format))
    fail("createDepthStencilImage", "format " + std::to_string(int(format)) + " has no depth");
  usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  if (hasStencil(format)) aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
  return createImage(ctx, {extent, format, usage, 1, 1, 0, VK_IMAGE_VIEW_TYPE_2D, aspect},
                     "createDepthStencilImage");
}

Image createDepthArrayImage(const Context& ctx, uint32_t size, uint32_t layers,
                            VkImageUsageFlags usage, VkFormat format) {
  if (!isDepthFormat(format) || hasStencil(format))
    fail("createDepthArrayImage", "format " + std::to_string(int(format)) + " is not depth-only");
  if (layers == 0) fail("createDepthArrayImage", "layer count is 0");
  usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  return createImage(ctx,
                     {{size, size}, format, usage, layers, 1, 0, VK_IMAGE_VIEW_TYPE_2D_ARRAY,
                      VK_IMAGE_ASPECT_DEPTH_BIT},
                     "createDepthArrayImage");
}

Image createCubeImage(const Context& ctx, uint32_t faceSize, VkFormat format,
                      VkImageUsageFlags usage, uint32_t mips) {
  if (isDepthFormat(format)) fail("createCubeImage", "depth cube maps are not supported");
  usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  return createImage(ctx,
                     {{faceSize, faceSize}, format, usage, 6, mips,
                      VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT, VK_IMAGE_VIEW_TYPE_CUBE,
                      VK_IMAGE_ASPECT_COLOR_BIT},
                     "createCubeImage");
}

void destroyImage(VkDevice device, Image& image) {
  const VkAllocationCallbacks* callbacks = image.source.callbacks;
  if (image.depthView) vkDestroyImageView(device, image.depthView, callbacks);
  if (image.view) vkDestroyImageView(device, image.view, callbacks);
  if (image.image) vkDestroyImage(device, image.image, callbacks);
  if (image.memory) freeResourceMemory(device, image.memory, image.source);
  image = {};
}

VkImageView createImageView(VkDevice device, VkImage image, VkImageViewType type, VkFormat format,
                            VkImageAspectFlags aspect, uint32_t baseLayer, uint32_t layerCount,
                            uint32_t baseMip, uint32_t mipCount,
                            const VkAllocationCallbacks* callbacks) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image;
  info.viewType = type;
  info.format = format;
  info.subresourceRange = {aspect, baseMip, mipCount, baseLayer, layerCount};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device, &info, callbacks, &view));
  return view;
}

uint32_t texelSize(VkFormat format, VkImageAspectFlags aspect) {
  if (aspect == VK_IMAGE_ASPECT_STENCIL_BIT && hasStencil(format)) return 1;
  if (aspect == VK_IMAGE_ASPECT_DEPTH_BIT) {
    switch (format) {
      case VK_FORMAT_D16_UNORM:
      case VK_FORMAT_D16_UNORM_S8_UINT: return 2;
      case VK_FORMAT_D32_SFLOAT:
      case VK_FORMAT_D32_SFLOAT_S8_UINT:
      case VK_FORMAT_X8_D24_UNORM_PACK32:
      case VK_FORMAT_D24_UNORM_S8_UINT: return 4;
      default: break;
    }
  }
  if (aspect == VK_IMAGE_ASPECT_COLOR_BIT) {
    switch (format) {
      case VK_FORMAT_R8_UNORM:
      case VK_FORMAT_R8_UINT: return 1;
      case VK_FORMAT_R16_SFLOAT:
      case VK_FORMAT_R8G8_UNORM: return 2;
      case VK_FORMAT_R8G8B8A8_UNORM:
      case VK_FORMAT_R8G8B8A8_SRGB:
      case VK_FORMAT_B8G8R8A8_UNORM:
      case VK_FORMAT_B8G8R8A8_SRGB:
      case VK_FORMAT_R16G16_SFLOAT:
      case VK_FORMAT_R32_SFLOAT:
      case VK_FORMAT_R32_UINT:
      case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
      case VK_FORMAT_A2B10G10R10_UNORM_PACK32: return 4;
      case VK_FORMAT_R16G16B16A16_SFLOAT:
      case VK_FORMAT_R32G32_SFLOAT:
      case VK_FORMAT_R32G32_UINT: return 8;
      case VK_FORMAT_R32G32B32A32_SFLOAT:
      case VK_FORMAT_R32G32B32A32_UINT: return 16;
      default: break;
    }
  }
  fail("texelSize", "format " + std::to_string(int(format)) + " with aspect " +
                        std::to_string(aspect) + " is not one this project copies");
}

}  // namespace spec::gpu

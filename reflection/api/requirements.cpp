// specularQueryRequirements / specularEnableRequiredFeatures: the Vulkan 1.3
// features and format features the module's passes use, and nothing else.
// - synchronization2: every barrier is vkCmdPipelineBarrier2;
// - dynamicRendering: every pass renders without render-pass objects;
// - maintenance4: glslang's SPIR-V 1.6 declares compute local sizes with
//   LocalSizeId (mandatory in 1.3 anyway);
// - drawIndirectFirstInstance: the reflected scene's indirect draws carry the
//   instance in firstInstance.
// Not needed, so not asked: vertexPipelineStoresAndAtomics (vertex shaders
// only read storage buffers, declared readonly), fragmentStoresAndAtomics (no
// fragment shader writes a buffer), multiDrawIndirect (every indirect draw has
// drawCount 1).
#include "reflection/api/requirements.h"

#include <cstdio>
#include <cstring>

#include "reflection/api/api_errors.h"
#include "specular/reflections.h"

namespace spec::reflection::api {

const char* const kRequiredFeatureNames =
    "synchronization2, dynamicRendering, maintenance4, drawIndirectFirstInstance";
const char* const kRequiredFormatFeatureNames =
    "R32G32B32A32_SFLOAT: COLOR_ATTACHMENT, SAMPLED_IMAGE, SAMPLED_IMAGE_FILTER_LINEAR, "
    "STORAGE_IMAGE; "
    "D32_SFLOAT: DEPTH_STENCIL_ATTACHMENT, SAMPLED_IMAGE; "
    "D32_SFLOAT_S8_UINT or D24_UNORM_S8_UINT: DEPTH_STENCIL_ATTACHMENT; "
    "R8G8B8A8_UNORM: SAMPLED_IMAGE, TRANSFER_DST; "
    "the host's colour format: COLOR_ATTACHMENT_BLEND; "
    "the host's mask depth format: SAMPLED_IMAGE; "
    "the host's shadow-map format: SAMPLED_IMAGE, SAMPLED_IMAGE_DEPTH_COMPARISON";

namespace {

struct InstanceFunctions {
  PFN_vkGetPhysicalDeviceProperties properties = nullptr;
  PFN_vkGetPhysicalDeviceFeatures2 features2 = nullptr;
  PFN_vkGetPhysicalDeviceFormatProperties2 formatProperties = nullptr;
};

InstanceFunctions load(VkInstance instance, PFN_vkGetInstanceProcAddr gipa) {
  InstanceFunctions f;
  f.properties = reinterpret_cast<PFN_vkGetPhysicalDeviceProperties>(
      gipa(instance, "vkGetPhysicalDeviceProperties"));
  f.features2 = reinterpret_cast<PFN_vkGetPhysicalDeviceFeatures2>(
      gipa(instance, "vkGetPhysicalDeviceFeatures2"));
  f.formatProperties = reinterpret_cast<PFN_vkGetPhysicalDeviceFormatProperties2>(
      gipa(instance, "vkGetPhysicalDeviceFormatProperties2"));
  if (!f.properties || !f.features2 || !f.formatProperties)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT,
            "getInstanceProcAddr gives no vkGetPhysicalDeviceProperties/Features2/"
            "FormatProperties2 for this instance");
  return f;
}

std::string formatName(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "R32G32B32A32_SFLOAT";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "R16G16B16A16_SFLOAT";
    case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
    case VK_FORMAT_B8G8R8A8_UNORM: return "B8G8R8A8_UNORM";
    case VK_FORMAT_B8G8R8A8_SRGB: return "B8G8R8A8_SRGB";
    case VK_FORMAT_D32_SFLOAT: return "D32_SFLOAT";
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return "D32_SFLOAT_S8_UINT";
    case VK_FORMAT_D24_UNORM_S8_UINT: return "D24_UNORM_S8_UINT";
    case VK_FORMAT_X8_D24_UNORM_PACK32: return "X8_D24_UNORM_PACK32";
    case VK_FORMAT_D16_UNORM: return "D16_UNORM";
    default: return "VkFormat " + std::to_string(int(format));
  }
}

struct FeatureBit {
  VkFormatFeatureFlags2 bit;
  const char* name;
};

constexpr FeatureBit kFeatureBits[] = {
    {VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT, "COLOR_ATTACHMENT"},
    {VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BLEND_BIT, "COLOR_ATTACHMENT_BLEND"},
    {VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT, "SAMPLED_IMAGE"},
    {VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "SAMPLED_IMAGE_FILTER_LINEAR"},
    {VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT, "SAMPLED_IMAGE_DEPTH_COMPARISON"},
    {VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT, "DEPTH_STENCIL_ATTACHMENT"},
    {VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT, "TRANSFER_DST"},
    {VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT, "STORAGE_IMAGE"},
};

// Empty when `format` has every feature of `needed` with optimal tiling.
std::string missingFormatFeature(const InstanceFunctions& f, VkPhysicalDevice device,
                                 VkFormat format, VkFormatFeatureFlags2 needed, const char* role) {
  VkFormatProperties3 properties3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 properties{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &properties3};
  f.formatProperties(device, format, &properties);
  for (const FeatureBit& feature : kFeatureBits) {
    if ((needed & feature.bit) && !(properties3.optimalTilingFeatures & feature.bit))
      return formatName(format) + " (" + role + ") lacks " + feature.name;
  }
  return {};
}

}  // namespace

RequirementCheck checkRequirements(VkInstance instance, VkPhysicalDevice device,
                                   PFN_vkGetInstanceProcAddr gipa, VkFormat colorFormat,
                                   VkFormat maskDepthFormat, VkFormat shadowMapFormat) {
  if (!instance || !device || !gipa)
    apiFail(SPECULAR_ERROR_INVALID_ARGUMENT, "instance, physicalDevice and getInstanceProcAddr must be set");
  const InstanceFunctions f = load(instance, gipa);
  RequirementCheck check;
  VkPhysicalDeviceProperties properties{};
  f.properties(device, &properties);
  if (properties.apiVersion < VK_API_VERSION_1_3) {
    check.missing = std::string("'") + properties.deviceName + "' does not support Vulkan 1.3";
    return check;
  }
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f2.pNext = &f13;
  f.features2(device, &f2);
  const struct {
    VkBool32 present;
    const char* name;
  } features[] = {{f13.synchronization2, "synchronization2"},
                  {f13.dynamicRendering, "dynamicRendering"},
                  {f13.maintenance4, "maintenance4"},
                  {f2.features.drawIndirectFirstInstance, "drawIndirectFirstInstance"}};
  for (const auto& feature : features) {
    if (!feature.present) {
      check.missing = std::string("no ") + feature.name;
      return check;
    }
  }

  constexpr VkFormatFeatureFlags2 kSampledDepth = VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT;
  const struct {
    VkFormat format;
    VkFormatFeatureFlags2 needed;
    const char* role;
  } formats[] = {
      {VK_FORMAT_R32G32B32A32_SFLOAT,
       VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT |
           VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT | VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT,
       "reflected radiance and mesh reflector cube maps (built as storage images)"},
      {VK_FORMAT_D32_SFLOAT,
       VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT,
       "back-face depth"},
      {VK_FORMAT_R8G8B8A8_UNORM,
       VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT,
       "base colour stand-in"},
      {colorFormat, VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BLEND_BIT, "the host's colour target"},
      {maskDepthFormat, kSampledDepth, "the host's mask depth"},
      {shadowMapFormat, kSampledDepth | VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT,
       "the host's shadow maps"},
  };
  for (const auto& format : formats) {
    if (format.format == VK_FORMAT_UNDEFINED) continue;
    check.missing = missingFormatFeature(f, device, format.format, format.needed, format.role);
    if (!check.missing.empty()) return check;
  }
  for (VkFormat candidate : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
    if (missingFormatFeature(f, device, candidate, VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT,
                             "")
            .empty()) {
      check.depthStencilFormat = candidate;
      return check;
    }
  }
  check.missing = "neither D32_SFLOAT_S8_UINT nor D24_UNORM_S8_UINT is a depth-stencil attachment";
  return check;
}

}  // namespace spec::reflection::api

using namespace spec::reflection::api;

extern "C" {

uint32_t specularGetVersion(void) { return SPECULAR_HEADER_VERSION; }

const char* specularResultName(SpecularResult result) {
  switch (result) {
    case SPECULAR_SUCCESS: return "SPECULAR_SUCCESS";
    case SPECULAR_ERROR_INVALID_ARGUMENT: return "SPECULAR_ERROR_INVALID_ARGUMENT";
    case SPECULAR_ERROR_UNSUPPORTED_DEVICE: return "SPECULAR_ERROR_UNSUPPORTED_DEVICE";
    case SPECULAR_ERROR_UNSUPPORTED_FORMAT: return "SPECULAR_ERROR_UNSUPPORTED_FORMAT";
    case SPECULAR_ERROR_OUT_OF_HOST_MEMORY: return "SPECULAR_ERROR_OUT_OF_HOST_MEMORY";
    case SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY: return "SPECULAR_ERROR_OUT_OF_DEVICE_MEMORY";
    case SPECULAR_ERROR_VULKAN: return "SPECULAR_ERROR_VULKAN";
    case SPECULAR_ERROR_STRUCT_VERSION: return "SPECULAR_ERROR_STRUCT_VERSION";
    case SPECULAR_ERROR_NOT_STAR_SHAPED: return "SPECULAR_ERROR_NOT_STAR_SHAPED";
    case SPECULAR_ERROR_NOT_IMPLEMENTED: return "SPECULAR_ERROR_NOT_IMPLEMENTED";
    case SPECULAR_ERROR_INTERNAL: return "SPECULAR_ERROR_INTERNAL";
    case SPECULAR_RESULT_MAX_ENUM: break;  // not a result
  }
  return "SPECULAR_ERROR_UNKNOWN";
}

SpecularResult specularQueryRequirements(VkInstance instance, VkPhysicalDevice physicalDevice,
                                         PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                                         SpecularRequirements* requirements) {
  return guarded(nullptr, nullptr, "specularQueryRequirements", [&] {
    checkStruct(requirements, SPECULAR_STRUCT_TYPE_REQUIREMENTS, sizeof(SpecularRequirements),
                "requirements");
    const RequirementCheck check =
        checkRequirements(instance, physicalDevice, getInstanceProcAddr, requirements->colorFormat,
                          requirements->maskDepthFormat, requirements->shadowMapFormat);
    requirements->apiVersion = VK_API_VERSION_1_3;
    requirements->featureNames = kRequiredFeatureNames;
    requirements->formatFeatureNames = kRequiredFormatFeatureNames;
    requirements->supported = check.missing.empty() ? VK_TRUE : VK_FALSE;
    std::snprintf(requirements->reason, sizeof(requirements->reason), "%s", check.missing.c_str());
  });
}

SpecularResult specularEnableRequiredFeatures(VkPhysicalDeviceFeatures* features10,
                                              VkPhysicalDeviceVulkan12Features* /*features12*/,
                                              VkPhysicalDeviceVulkan13Features* features13) {
  if (!features10 || !features13) return SPECULAR_ERROR_INVALID_ARGUMENT;
  features10->drawIndirectFirstInstance = VK_TRUE;
  features13->synchronization2 = VK_TRUE;
  features13->dynamicRendering = VK_TRUE;
  features13->maintenance4 = VK_TRUE;
  return SPECULAR_SUCCESS;
}

}  // extern "C"

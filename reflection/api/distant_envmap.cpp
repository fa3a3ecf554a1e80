#include "reflection/api/distant_envmap.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "engine/gpu/barriers.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/rendering.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "host_distant_capture_frag.spv.h"
#include "host_distant_env_frag.spv.h"
#include "host_distant_env_vert.spv.h"
#include "host_reflector_vert.spv.h"
#include "reflection/api/api_errors.h"
#include "reflection/api/api_pipelines.h"
#include "reflection/api/frame_plan.h"
#include "reflection/solver/reflector_cube_map.h"
#include "shared/host_api.h"

namespace spec::reflection::api {
namespace {

constexpr VkShaderStageFlags kGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
constexpr VkFormat kCaptureDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kMinFaceSize = 16, kMaxFaceSize = 1024;

template <typename T>
void append(std::vector<uint8_t>& key, const T& value) {
  const auto* bytes = reinterpret_cast<const uint8_t*>(&value);
  key.insert(key.end(), bytes, bytes + sizeof(T));
}

// Everything the capture of `x` shows: O, the face size and depth range,
// each distant instance (its mesh, transform and material), the lights and
// the shadow maps' matrices.
std::vector<uint8_t> captureKey(const FramePlan& plan, const PlannedReflector& x) {
  const SpecularFrameDesc& f = *plan.frame;
  std::vector<uint8_t> key;
  append(key, x.convexSphere);
  append(key, x.envFaceSize);
  append(key, x.envDepthRange);
  for (uint32_t i = 0; i < f.instanceCount; ++i) {
    if (!x.envMapped[i]) continue;
    append(key, i);
    append(key, f.instances[i].mesh);
    append(key, plan.objectToWorld[i]);
    const SpecularMaterial& m = f.instances[i].material;  // field by field: it has padding
    append(key, m.baseColor);
    append(key, m.emissive);
    append(key, m.metallic);
    append(key, m.roughness);
    append(key, m.baseColorView);
    append(key, m.baseColorSampler);
  }
  for (uint32_t i = 0; i < f.lightCount; ++i) append(key, f.lights[i]);
  append(key, f.shadows.depthArrayView);
  for (uint32_t i = 0; f.shadows.depthArrayView && i < 16 * f.shadows.layerCount; ++i)
    append(key, f.shadows.layerMatrices[i]);
  return key;
}

// World to the clip space of cube face `face` seen from `origin` (the cube's
// own layout: +X, -X, +Y, -Y, +Z, -Z, s to the right and t down the image),
// depth 0 at `range.x` and 1 at `range.y`.
glm::mat4 faceViewProjection(uint32_t face, const glm::vec3& origin, const glm::vec2& range) {
  const glm::vec3 forward = cubeFaceDirection(face, 0.5f, 0.5f);
  const glm::vec3 right = cubeFaceDirection(face, 1.0f, 0.5f) - forward;  // +1 in x at the face's edge
  const glm::vec3 down = cubeFaceDirection(face, 0.5f, 1.0f) - forward;
  const float n = range.x, far = range.y;
  const glm::vec3 depth = forward * (far / (far - n));
  glm::mat4 m(0.0f);  // rows: x, y, z, w of clip space
  for (int k = 0; k < 3; ++k) {
    m[k][0] = right[k];
    m[k][1] = down[k];
    m[k][2] = depth[k];
    m[k][3] = forward[k];
  }
  m[3][2] = -far * n / (far - n);
  glm::mat4 translate(1.0f);
  translate[3] = glm::vec4(-origin, 1.0f);
  return m * translate;
}

template <size_t V, size_t F>
VkPipeline graphicsPipeline(SpecularContext_T& c, VkPipelineLayout layout, const uint32_t (&vertex)[V],
                            const uint32_t (&fragment)[F], gpu::GraphicsPipelineDesc desc) {
  const VkAllocationCallbacks* cb = c.distantPipelines.callbacks;
  VkShaderModule vs = gpu::createShaderModule(c.gpu.device, vertex, cb);
  gpu::ScopeExit releaseVertex([&] { vkDestroyShaderModule(c.gpu.device, vs, cb); });
  VkShaderModule fs = gpu::createShaderModule(c.gpu.device, fragment, cb);
  gpu::ScopeExit releaseFragment([&] { vkDestroyShaderModule(c.gpu.device, fs, cb); });
  desc.vertexShader = vs;
  desc.fragmentShader = fs;
  return gpu::createGraphicsPipeline(c.gpu.device, layout, desc, cb);
}

void ensurePipelines(SpecularContext_T& c) {
  DistantPipelines& d = c.distantPipelines;
  if (d.env) return;
  const VkDevice device = c.gpu.device;
  const VkAllocationCallbacks* cb = d.callbacks = c.desc.allocationCallbacks;
  if (!d.cubeSet) {
    const gpu::DescriptorBinding cube{0, kSampled, VK_SHADER_STAGE_FRAGMENT_BIT};
    d.cubeSet = gpu::createDescriptorSetLayout(device, {&cube, 1}, cb);
  }
  if (!d.envLayout) {
    const VkDescriptorSetLayout sets[] = {c.pipelines.meshSet, c.pipelines.drawSet, c.pipelines.textureSet,
                                          d.cubeSet};
    const VkPushConstantRange push{kGraphics, 0, sizeof(gpu_shared::HostDistantPush)};
    d.envLayout = gpu::createPipelineLayout(device, sets, {&push, 1}, cb);
  }
  if (!d.sampler) d.sampler = gpu::createSampler(device, {}, cb);
  if (!d.capture) {
    gpu::GraphicsPipelineDesc desc;
    desc.cullMode = VK_CULL_MODE_NONE;  // two-sided, as the reflected scene
    desc.colorFormats = {kReflectionFormat};
    desc.depthFormat = kCaptureDepthFormat;
    desc.cache = c.desc.pipelineCache;
    d.capture = graphicsPipeline(c, c.pipelines.drawLayout, spv_host_reflector_vert, spv_host_distant_capture_frag,
                                 desc);
  }
  gpu::GraphicsPipelineDesc desc = reflectedSceneState(c.desc.pipelineCache, c.depthStencilFormat);
  desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  desc.depthWrite = false;
  // One side of the mirror's mesh is enough (the module's back-face pass
  // culls front faces by this winding; should a host's differ, the other
  // side finds the same front point).
  desc.cullMode = VK_CULL_MODE_BACK_BIT;
  desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  d.env = graphicsPipeline(c, d.envLayout, spv_host_distant_env_vert, spv_host_distant_env_frag, desc);
}

// The slot's cube of `faceSize` texels, with its face views, depth and set.
void ensureCapture(SpecularContext_T& c, DistantCapture& capture, uint32_t faceSize, const std::string& name) {
  if (capture.cube.image && capture.faceSize == faceSize) return;
  destroyDistantCapture(c.gpu, capture);
  const VkDevice device = c.gpu.device;
  const VkAllocationCallbacks* cb = c.gpu.allocationCallbacks;
  allocating(name + "'s " + std::to_string(faceSize) + "-texel environment map of its distant instances", [&] {
    capture.cube = gpu::createCubeImage(c.gpu, faceSize, kReflectionFormat,
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    capture.depth = gpu::createDepthStencilImage(c.gpu, {faceSize, faceSize}, 0, kCaptureDepthFormat);
  });
  for (uint32_t face = 0; face < 6; ++face)
    capture.faceViews[face] = gpu::createImageView(device, capture.cube.image, VK_IMAGE_VIEW_TYPE_2D,
                                                   kReflectionFormat, VK_IMAGE_ASPECT_COLOR_BIT, face, 1, 0, 1, cb);
  const VkDescriptorPoolSize size{kSampled, 1};
  capture.pool = gpu::createDescriptorPool(device, 1, {&size, 1}, cb);
  capture.set = gpu::allocateDescriptorSet(device, capture.pool, c.distantPipelines.cubeSet);
  gpu::DescriptorWriter(capture.set)
      .image(0, kSampled, capture.cube.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, c.distantPipelines.sampler)
      .update(device);
  capture.faceSize = faceSize;
}

}  // namespace

// Derivation. A point V at distance d from O reflects, for the eye ray that
// meets the sphere (radius R) at P with incidence angle theta, along the
// direction from P to V; the environment map looks the same reflected
// direction up as if from O, where V lies at an angle e away with
// sin e = R sin(theta) / d (the triangle O P V), in the plane of incidence.
// In that plane a convex mirror spreads a beam from the eye (its distance
// D from P) by 1 + 2 D / (R cos theta) (the tangential focal length
// R cos theta / 2), so one pixel, 1 / f radians of eye rays, turns the
// reflected direction by (1 + 2 D / (R cos theta)) / f, and V's image moves
// by e f / (1 + 2 D / (R cos theta)) < e f R cos(theta) / (2 D)
// ~ f R^2 sin(theta) cos(theta) / (2 d D) <= f R^2 / (4 d D) pixels
// (e is a small fraction of a pixel's angle there, so e ~ sin e). With
// D >= |EO| - R, the error stays within tol pixels for every V beyond
// d = f R^2 / (4 tol (|EO| - R)).
// The face size: a texel spans at most 2 / N radians (at a face's centre);
// a pixel's footprint in reflected directions is smallest across the plane
// of incidence, (1 + 2 D cos(theta) / R) / f, which over the mirror's disc
// up to theta = 60 degrees (three quarters of its area) is at least
// (1 + D / R) / f: N = 2 f / (1 + D / R) keeps texels within a pixel there;
// towards the outline the map is magnified along it.
DistantBudget distantBudget(const glm::vec4& sphere, const glm::vec3& eye, float pixelsPerRadian,
                            float tolerancePixels) {
  const float radius = sphere.w;
  const float nearest = glm::length(eye - glm::vec3(sphere)) - radius;  // D's least value
  DistantBudget budget;
  if (!(nearest > 0.0f) || !(radius > 0.0f)) return budget;
  // 1% to spare for e ~ sin e and float rounding.
  budget.switchDistance = 1.01f * pixelsPerRadian * radius * radius / (4.0f * tolerancePixels * nearest);
  const float texels = 2.0f * pixelsPerRadian / (1.0f + nearest / radius);
  // Clamped as a float first: a host's projection can make f anything.
  budget.faceSize = std::clamp(uint32_t(std::ceil(std::min(texels, float(kMaxFaceSize)) / 8.0f)) * 8u,
                               kMinFaceSize, kMaxFaceSize);
  return budget;
}

void planDistant(const SpecularContext_T& c, const FramePlan& plan, PlannedReflector& x, float pixelsPerRadian) {
  const SpecularFrameDesc& f = *plan.frame;
  x.envMapped.assign(f.instanceCount, 0);
  x.anyEnvMapped = false;
  if ((c.desc.disabledSkipRules & SPECULAR_SKIP_DISTANT_BY_ENVMAP) || !(x.convexSphere.w > 0.0f)) return;
  const DistantBudget budget = distantBudget(x.convexSphere, plan.eye, pixelsPerRadian, kDistantEnvMapPixels);
  if (budget.faceSize == 0) return;
  const glm::vec3 o(x.convexSphere);
  float nearest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
  for (uint32_t i = 0; i < f.instanceCount; ++i) {
    if (!x.solves[i]) continue;
    const glm::vec4 ball = worldBounds(*f.instances[i].mesh, plan.objectToWorld[i]);
    const float distance = glm::length(glm::vec3(ball) - o);
    if (!(ball.w > 0.0f) || !(distance - ball.w >= budget.switchDistance)) continue;
    x.envMapped[i] = 1;
    x.solves[i] = 0;
    x.anyEnvMapped = true;
    nearest = std::min(nearest, distance - ball.w);
    farthest = std::max(farthest, distance + ball.w);
  }
  x.envFaceSize = budget.faceSize;
  // Nothing it shows is nearer than the switch distance from O.
  x.envDepthRange = glm::vec2(0.5f * nearest, 1.01f * farthest);
}

void bindDistant(SpecularContext_T& c, FramePlan& plan) {
  FrameSlot& slot = c.slots[plan.slotIndex];
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    PlannedReflector& x = plan.reflectors[r];
    if (!x.onScreen || !x.anyEnvMapped) continue;
    ensurePipelines(c);
    DistantCapture& capture = slot.reflectors[r].distant;
    ensureCapture(c, capture, x.envFaceSize,
                  "frame slot " + std::to_string(plan.slotIndex) + ", reflector " + std::to_string(r));
    std::vector<uint8_t> key = captureKey(plan, x);
    x.recapture = !capture.valid || key != capture.key || plan.frame->verticesChanged;
    capture.key = std::move(key);
    capture.valid = true;
  }
}

bool recordDistantCapture(VkCommandBuffer cmd, SpecularContext_T& c, const FramePlan& plan, uint32_t r) {
  const PlannedReflector& x = plan.reflectors[r];
  if (!x.anyEnvMapped || !x.recapture) return false;
  DistantCapture& capture = c.slots[plan.slotIndex].reflectors[r].distant;
  const SpecularFrameDesc& f = *plan.frame;
  const VkExtent2D extent{capture.faceSize, capture.faceSize};
  gpu::imageBarrier(cmd, capture.cube.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_NONE, gpu::image_use::ColorAttachment.stage, gpu::image_use::ColorAttachment.access);
  gpu_shared::HostDrawPush push{};
  push.eye = glm::vec3(x.convexSphere);
  push.lightCount = plan.lightCount;
  for (uint32_t face = 0; face < 6; ++face) {
    // The previous face's depth writes are done with before this face clears it.
    gpu::imageBarrier(cmd, capture.depth.image, capture.depth.aspect, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                      gpu::image_use::DepthStencilAttachment.stage, gpu::image_use::DepthStencilAttachment.access,
                      gpu::image_use::DepthStencilAttachment.stage, gpu::image_use::DepthStencilAttachment.access);
    VkClearValue black{}, far{};
    far.depthStencil = {1.0f, 0};
    const VkRenderingAttachmentInfo color = gpu::renderingAttachment(
        capture.faceViews[face], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, black);
    const VkRenderingAttachmentInfo depth = gpu::renderingAttachment(
        capture.depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, VK_ATTACHMENT_LOAD_OP_CLEAR, far);
    gpu::beginRendering(cmd, extent, {&color, 1}, &depth);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, c.distantPipelines.capture);
    push.viewProjection = faceViewProjection(face, push.eye, x.envDepthRange);
    for (uint32_t i = 0; i < f.instanceCount; ++i) {
      if (!x.envMapped[i]) continue;
      const VkDescriptorSet sets[] = {plan.instanceMeshSets[i], x.drawSet, plan.instanceTextureSets[i]};
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, c.pipelines.drawLayout, 0, 3, sets, 0, nullptr);
      push.instance = i;
      vkCmdPushConstants(cmd, c.pipelines.drawLayout, kGraphics, 0, sizeof(push), &push);
      vkCmdDraw(cmd, f.instances[i].mesh->desc.indexCount, 1, 0, 0);
    }
    vkCmdEndRendering(cmd);
  }
  gpu::imageBarrier(cmd, capture.cube.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, gpu::image_use::ColorAttachment.stage,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  ++capture.captures;
  return true;
}

void recordDistantEnvironment(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                              uint32_t r) {
  const PlannedReflector& x = plan.reflectors[r];
  if (!x.anyEnvMapped) return;
  const DistantPipelines& d = c.distantPipelines;
  const DistantCapture& capture = c.slots[plan.slotIndex].reflectors[r].distant;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, d.env);
  const VkDescriptorSet sets[] = {x.meshSet, x.drawSet, x.textureSet, capture.set};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, d.envLayout, 0, 4, sets, 0, nullptr);
  gpu_shared::HostDistantPush push{};
  push.viewProjection = plan.viewProjection;
  push.eye = plan.eye;
  push.instance = x.drawEntry;
  push.sphere = x.convexSphere;
  vkCmdPushConstants(cmd, d.envLayout, kGraphics, 0, sizeof(push), &push);
  vkCmdDraw(cmd, x.host->mesh->desc.indexCount, 1, 0, 0);
}

void destroyDistantCapture(const gpu::Context& ctx, DistantCapture& capture) {
  const VkAllocationCallbacks* cb = ctx.allocationCallbacks;
  for (VkImageView view : capture.faceViews)
    if (view) vkDestroyImageView(ctx.device, view, cb);
  if (capture.pool) vkDestroyDescriptorPool(ctx.device, capture.pool, cb);
  if (capture.cube.image) gpu::destroyImage(ctx.device, capture.cube);
  if (capture.depth.image) gpu::destroyImage(ctx.device, capture.depth);
  const uint32_t captures = capture.captures;
  capture = DistantCapture{};
  capture.captures = captures;
}

void destroyDistantPipelines(VkDevice device, DistantPipelines& d) {
  const VkAllocationCallbacks* cb = d.callbacks;
  for (VkPipeline pipeline : {d.capture, d.env})
    if (pipeline) vkDestroyPipeline(device, pipeline, cb);
  if (d.envLayout) vkDestroyPipelineLayout(device, d.envLayout, cb);
  if (d.cubeSet) vkDestroyDescriptorSetLayout(device, d.cubeSet, cb);
  if (d.sampler) vkDestroySampler(device, d.sampler, cb);
  d = DistantPipelines{};
}

}  // namespace spec::reflection::api

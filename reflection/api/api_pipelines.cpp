#include "reflection/api/api_pipelines.h"

#include <exception>

#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "host_compact_comp.spv.h"
#include "host_cube_raster_frag.spv.h"
#include "host_cube_raster_vert.spv.h"
#include "host_composite_frag.spv.h"
#include "host_mask_depth_frag.spv.h"
#include "host_mask_id_frag.spv.h"
#include "host_reflected_frag.spv.h"
#include "host_reflected_vert.spv.h"
#include "host_reflector_vert.spv.h"
#include "host_results_to_world_comp.spv.h"
#include "host_transform_comp.spv.h"
#include "reflection_fullscreen_vert.spv.h"
#include "shared/host_api.h"

namespace spec::reflection::api {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkShaderStageFlags kGraphics = kVertex | kFragment;
constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkShaderStageFlags kAll = kGraphics | kCompute;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

// A shader module destroyed at the end of the scope (pipelines keep their code).
struct Module {
  template <size_t N>
  Module(VkDevice device, const uint32_t (&code)[N], const VkAllocationCallbacks* callbacks)
      : device(device), callbacks(callbacks),
        module(gpu::createShaderModule(device, code, callbacks)) {}
  ~Module() { vkDestroyShaderModule(device, module, callbacks); }
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;
  VkDevice device;
  const VkAllocationCallbacks* callbacks;
  VkShaderModule module;
};

// Drawing into reflected radiance with the module's depth-stencil.
gpu::GraphicsPipelineDesc moduleTargetState(VkPipelineCache cache, VkFormat depthStencilFormat) {
  gpu::GraphicsPipelineDesc desc;
  desc.colorFormats = {kReflectionFormat};
  desc.depthFormat = depthStencilFormat;
  desc.stencilFormat = depthStencilFormat;
  desc.cache = cache;
  return desc;
}

}  // namespace

gpu::GraphicsPipelineDesc reflectedSceneState(VkPipelineCache cache, VkFormat depthStencilFormat) {
  gpu::GraphicsPipelineDesc desc = moduleTargetState(cache, depthStencilFormat);
  desc.cullMode = VK_CULL_MODE_NONE;
  desc.depthCompare = VK_COMPARE_OP_LESS;
  desc.stencilTest = true;
  desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_KEEP, 1);
  // The mask is only read. A write mask of 0 says so, and lets a rasterizer
  // test depth and stencil before a fragment shader that discards (the
  // reflected scene's): llvmpipe otherwise shades every fragment first, the
  // many outside the mask too.
  desc.stencilFront.writeMask = 0;
  desc.stencilBack = desc.stencilFront;
  return desc;
}

Pipelines createPipelines(VkDevice device, VkPipelineCache cache, VkFormat colorFormat,
                          VkFormat depthStencilFormat, SpecularMaskSource maskSource,
                          const VkAllocationCallbacks* cb) {
  Pipelines p;
  p.callbacks = cb;
  gpu::ScopeExit cleanup([&] {
    if (std::uncaught_exceptions() > 0) destroyPipelines(device, p);
  });
  const gpu::DescriptorBinding meshBindings[] = {{SPEC_HOST_MESH_POSITIONS, kStorage, kAll},
                                                 {SPEC_HOST_MESH_NORMALS, kStorage, kAll},
                                                 {SPEC_HOST_MESH_UVS, kStorage, kAll},
                                                 {SPEC_HOST_MESH_INDICES, kStorage, kAll}};
  p.meshSet = gpu::createDescriptorSetLayout(device, meshBindings, cb);
  const gpu::DescriptorBinding computeBindings[] = {
      {SPEC_HOST_COMPUTE_RESULTS, kStorage, kCompute},
      {SPEC_HOST_COMPUTE_COMPACTED, kStorage, kCompute},
      {SPEC_HOST_COMPUTE_COMMANDS, kStorage, kCompute},
      {SPEC_HOST_COMPUTE_LOCAL, kStorage, kCompute},
      {SPEC_HOST_COMPUTE_INSTANCES, kStorage, kCompute}};
  p.computeSet = gpu::createDescriptorSetLayout(device, computeBindings, cb);
  const gpu::DescriptorBinding drawBindings[] = {
      {SPEC_HOST_DRAW_INSTANCES, kStorage, kGraphics},
      {SPEC_HOST_DRAW_RESULTS, kStorage, kVertex},
      {SPEC_HOST_DRAW_LIGHTS, kStorage, kFragment},
      {SPEC_HOST_DRAW_SHADOWS, kStorage, kFragment},
      {SPEC_HOST_DRAW_SHADOW_MATRICES, kStorage, kFragment},
      {SPEC_HOST_DRAW_SHADOW_MAP, kSampled, kFragment},
      {SPEC_HOST_DRAW_BACK_DEPTH, kSampled, kFragment},
      {SPEC_HOST_DRAW_MASK, kSampled, kFragment},
      {SPEC_HOST_DRAW_REFLECTION, kSampled, kFragment}};
  p.drawSet = gpu::createDescriptorSetLayout(device, drawBindings, cb);
  const gpu::DescriptorBinding texture{SPEC_HOST_DRAW_BASE_COLOR, kSampled, kFragment};
  p.textureSet = gpu::createDescriptorSetLayout(device, {&texture, 1}, cb);

  const VkDescriptorSetLayout computeSets[] = {p.meshSet, p.computeSet};
  const VkPushConstantRange computePush{kCompute, 0, sizeof(gpu_shared::HostComputePush)};
  p.computeLayout = gpu::createPipelineLayout(device, computeSets, {&computePush, 1}, cb);
  const VkDescriptorSetLayout drawSets[] = {p.meshSet, p.drawSet, p.textureSet};
  const VkPushConstantRange drawPush{kGraphics, 0, sizeof(gpu_shared::HostDrawPush)};
  p.drawLayout = gpu::createPipelineLayout(device, drawSets, {&drawPush, 1}, cb);

  {
    Module transform(device, spv_host_transform_comp, cb);
    Module toWorld(device, spv_host_results_to_world_comp, cb);
    Module compact(device, spv_host_compact_comp, cb);
    p.transform = gpu::createComputePipeline(device, p.computeLayout, transform.module, nullptr,
                                             "main", cache, cb);
    p.resultsToWorld = gpu::createComputePipeline(device, p.computeLayout, toWorld.module,
                                                  nullptr, "main", cache, cb);
    p.compact = gpu::createComputePipeline(device, p.computeLayout, compact.module, nullptr,
                                           "main", cache, cb);
  }
  {
    // The mesh cube-map build, rasterised face by face (host_cube_raster.*):
    // the mesh set, then its HostInstance and each triangle's patch (the
    // patch cube is the second colour attachment).
    const gpu::DescriptorBinding bindings[] = {{0, kStorage, kVertex}, {1, kStorage, kVertex}};
    p.cubeBuildSet = gpu::createDescriptorSetLayout(device, bindings, cb);
    const VkDescriptorSetLayout sets[] = {p.meshSet, p.cubeBuildSet};
    const VkPushConstantRange push{kGraphics, 0, kCubeBuildPushBytes};
    p.cubeBuildLayout = gpu::createPipelineLayout(device, sets, {&push, 1}, cb);
    Module vertex(device, spv_host_cube_raster_vert, cb);
    Module fragment(device, spv_host_cube_raster_frag, cb);
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = vertex.module;
    desc.fragmentShader = fragment.module;
    desc.cullMode = VK_CULL_MODE_NONE;  // O sees the inside of a closed mesh
    desc.colorFormats = {kCubeBuildColorFormat, kPatchCubeFormat};
    desc.depthFormat = kCubeBuildDepthFormat;
    desc.cache = cache;
    p.cubeBuild = gpu::createGraphicsPipeline(device, p.cubeBuildLayout, desc, cb);
  }
  const gpu::GraphicsPipelineDesc moduleTarget = moduleTargetState(cache, depthStencilFormat);
  Module reflector(device, spv_host_reflector_vert, cb);
  {
    // The frontmost back faces (front faces culled), depth only. Only the
    // unmirrored variant is recorded (frame_record.cpp), so backFaces[1] is
    // not compiled: a pipeline fewer at every context's start-up.
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = reflector.module;
    desc.cullMode = VK_CULL_MODE_FRONT_BIT;
    desc.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    desc.depthFormat = kBackDepthFormat;
    desc.cache = cache;
    p.backFaces[0] = gpu::createGraphicsPipeline(device, p.drawLayout, desc, cb);
  }
  {
    // Stencil 1 where the mask source says the reflector is the visible surface.
    const bool fromIds = maskSource == SPECULAR_MASK_SOURCE_ID_IMAGE;
    Module fullscreen(device, spv_reflection_fullscreen_vert, cb);
    Module maskIds(device, spv_host_mask_id_frag, cb);
    Module maskDepth(device, spv_host_mask_depth_frag, cb);
    gpu::GraphicsPipelineDesc desc = moduleTarget;
    desc.vertexShader = fromIds ? fullscreen.module : reflector.module;
    desc.fragmentShader = fromIds ? maskIds.module : maskDepth.module;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthTest = false;
    desc.depthWrite = false;
    desc.stencilTest = true;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_REPLACE, 1);
    desc.stencilBack = desc.stencilFront;
    desc.colorWrite = false;
    p.mask = gpu::createGraphicsPipeline(device, p.drawLayout, desc, cb);
  }
  {
    Module vertex(device, spv_host_reflected_vert, cb);
    Module fragment(device, spv_host_reflected_frag, cb);
    gpu::GraphicsPipelineDesc desc = reflectedSceneState(cache, depthStencilFormat);
    desc.vertexShader = vertex.module;
    desc.fragmentShader = fragment.module;
    // A split reflector's patches share one pass, each in its own stencil
    // value (patch_pass.h).
    desc.dynamicStencilReference = true;
    p.reflected = gpu::createGraphicsPipeline(device, p.drawLayout, desc, cb);
  }
  {
    // The reflector again onto the host's colour target, adding its
    // reflection once per pixel, from its frontmost surface. Additive blending
    // adds every fragment that passes, and a depth test alone keeps only the
    // fragments nearer than those drawn before them: a farther surface drawn
    // first is added too. Culling back faces would mend that for closed
    // reflectors only (an open one, a bowl, shows both faces). So both kinds
    // get the same two draws: first the reflector's depth alone (LESS, written),
    // then the composite on the fragments at that depth. That test is
    // LESS_OR_EQUAL with the composite's depth pulled 2 depth units (Vulkan's
    // minimum resolvable difference, about a float's last bit there) nearer:
    // the two pipelines run the same vertex code (gl_Position precise), yet
    // nothing makes two pipelines round it alike to the last bit, and a
    // farther face lies more than 2 units behind except within a fraction of
    // a pixel of a fold. Both draw where the mask's stencil is not 0 (a
    // split reflector's mask holds its patch there, patch_pass.h), and the
    // composite's stencil pass op zeroes it, so that a second fragment passing
    // the depth test there (or two faces meeting on a pixel centre) fails the
    // stencil test instead of adding again. Neither draw culls, so the winding
    // of mirrored transforms does not matter.
    gpu::GraphicsPipelineDesc desc = moduleTarget;
    desc.colorFormats = {colorFormat};
    desc.vertexShader = reflector.module;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthCompare = VK_COMPARE_OP_LESS;
    desc.stencilTest = true;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_NOT_EQUAL, VK_STENCIL_OP_KEEP, 0);
    desc.stencilBack = desc.stencilFront;
    desc.colorWrite = false;
    p.compositeDepth = gpu::createGraphicsPipeline(device, p.drawLayout, desc, cb);

    Module fragment(device, spv_host_composite_frag, cb);
    desc.fragmentShader = fragment.module;
    desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    desc.depthWrite = false;
    desc.depthBias = true;
    desc.depthBiasConstant = -2.0f;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_NOT_EQUAL, VK_STENCIL_OP_ZERO, 0);
    desc.stencilBack = desc.stencilFront;
    desc.colorWrite = true;
    desc.blend = gpu::BlendMode::Additive;
    p.composite = gpu::createGraphicsPipeline(device, p.drawLayout, desc, cb);
  }
  return p;
}

void destroyPipelines(VkDevice device, Pipelines& p) {
  const VkAllocationCallbacks* cb = p.callbacks;
  const VkPipeline pipelines[] = {p.transform, p.resultsToWorld, p.compact, p.backFaces[0],
                                  p.backFaces[1], p.mask, p.reflected, p.compositeDepth, p.composite,
                                  p.cubeBuild};
  for (VkPipeline pipeline : pipelines)
    if (pipeline) vkDestroyPipeline(device, pipeline, cb);
  if (p.computeLayout) vkDestroyPipelineLayout(device, p.computeLayout, cb);
  if (p.drawLayout) vkDestroyPipelineLayout(device, p.drawLayout, cb);
  if (p.cubeBuildLayout) vkDestroyPipelineLayout(device, p.cubeBuildLayout, cb);
  const VkDescriptorSetLayout layouts[] = {p.meshSet, p.computeSet, p.drawSet, p.textureSet,
                                           p.cubeBuildSet};
  for (VkDescriptorSetLayout layout : layouts)
    if (layout) vkDestroyDescriptorSetLayout(device, layout, cb);
  p = Pipelines{};
}

}  // namespace spec::reflection::api

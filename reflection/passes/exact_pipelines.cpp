#include "reflection/passes/exact_pipelines.h"

#include "engine/gpu/descriptors.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/scope_exit.h"
#include "engine/gpu/shader_module.h"
#include "engine/render/frame_targets.h"
#include "reflected_scene_frag.spv.h"
#include "reflected_scene_vert.spv.h"
#include "reflection_backface_vert.spv.h"
#include "reflection_compact_comp.spv.h"
#include "reflection_composite_frag.spv.h"
#include "reflection_fullscreen_vert.spv.h"
#include "reflection_mask_frag.spv.h"
#include "reflector_surface_vert.spv.h"
#include "shared/reflection_passes.h"

namespace spec::reflection::detail {

namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkShaderStageFlags kGraphics = kVertex | kFragment;
constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kSampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

// A shader module destroyed at the end of the scope (pipelines keep their code).
struct Module {
  template <size_t N>
  Module(VkDevice device, const uint32_t (&code)[N])
      : device(device), module(gpu::createShaderModule(device, code)) {}
  ~Module() { vkDestroyShaderModule(device, module, nullptr); }
  Module(const Module&) = delete;
  Module& operator=(const Module&) = delete;
  VkDevice device;
  VkShaderModule module;
};

gpu::GraphicsPipelineDesc attachmentsOfReflectionTarget() {
  gpu::GraphicsPipelineDesc desc;
  desc.colorFormats = {render::kColorFormat};
  desc.depthFormat = render::kDepthStencilFormat;
  desc.stencilFormat = render::kDepthStencilFormat;
  return desc;
}

}  // namespace

void createExactPipelines(VkDevice device, ExactReflections& r) {
  const gpu::DescriptorBinding computeBindings[] = {
      {SPEC_COMPACT_BINDING_INDICES, kStorage, kCompute},
      {SPEC_COMPACT_BINDING_RESULTS, kStorage, kCompute},
      {SPEC_COMPACT_BINDING_REFLECTED, kStorage, kCompute},
      {SPEC_COMPACT_BINDING_COMPACTED, kStorage, kCompute},
      {SPEC_COMPACT_BINDING_COMMANDS, kStorage, kCompute}};
  r.computeSetLayout = gpu::createDescriptorSetLayout(device, computeBindings);
  const gpu::DescriptorBinding drawBindings[] = {
      {SPEC_REFLECT_BINDING_POSITIONS, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_ATTRIBUTES, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_INSTANCES, kStorage, kGraphics},
      {SPEC_REFLECT_BINDING_MATERIALS, kStorage, kFragment},
      {SPEC_REFLECT_BINDING_LIGHTS, kStorage, kFragment},
      {SPEC_REFLECT_BINDING_SHADOWS, kStorage, kFragment},
      {SPEC_REFLECT_BINDING_SHADOW_MATRICES, kStorage, kFragment},
      {SPEC_REFLECT_BINDING_SHADOW_MAP, kSampled, kFragment},
      {SPEC_REFLECT_BINDING_RESULTS, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_REFLECTED, kStorage, kVertex},
      {SPEC_REFLECT_BINDING_BACK_DEPTH, kSampled, kFragment},
      {SPEC_REFLECT_BINDING_INSTANCE_IDS, kSampled, kFragment},
      {SPEC_REFLECT_BINDING_REFLECTION, kSampled, kFragment}};
  r.drawSetLayout = gpu::createDescriptorSetLayout(device, drawBindings);
  const gpu::DescriptorBinding texture{SPEC_REFLECT_BINDING_BASE_COLOR, kSampled, kFragment};
  r.textureSetLayout = gpu::createDescriptorSetLayout(device, {&texture, 1});

  const VkPushConstantRange computePush{kCompute, 0, sizeof(gpu_shared::ReflectionPush)};
  r.computeLayout = gpu::createPipelineLayout(device, {&r.computeSetLayout, 1}, {&computePush, 1});
  const VkDescriptorSetLayout drawSets[] = {r.drawSetLayout, r.textureSetLayout};
  const VkPushConstantRange drawPush{kGraphics, 0, sizeof(gpu_shared::ReflectionPush)};
  r.drawLayout = gpu::createPipelineLayout(device, drawSets, {&drawPush, 1});

  {
    Module compact(device, spv_reflection_compact_comp);
    r.compactPipeline = gpu::createComputePipeline(device, r.computeLayout, compact.module);
  }
  {
    // Pass 1: the frontmost back faces (front faces culled), depth only.
    Module vertex(device, spv_reflection_backface_vert);
    for (uint32_t mirrored = 0; mirrored < 2; ++mirrored) {
      gpu::GraphicsPipelineDesc desc;
      desc.vertexShader = vertex.module;
      desc.cullMode = VK_CULL_MODE_FRONT_BIT;
      desc.frontFace = mirrored ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
      desc.depthFormat = kBackDepthFormat;
      r.backFacePipelines[mirrored] = gpu::createGraphicsPipeline(device, r.drawLayout, desc);
    }
  }
  {
    // Pass 3: stencil 1 where the instance id is the reflector's.
    Module vertex(device, spv_reflection_fullscreen_vert);
    Module fragment(device, spv_reflection_mask_frag);
    gpu::GraphicsPipelineDesc desc = attachmentsOfReflectionTarget();
    desc.vertexShader = vertex.module;
    desc.fragmentShader = fragment.module;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthTest = false;
    desc.depthWrite = false;
    desc.stencilTest = true;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_ALWAYS, VK_STENCIL_OP_REPLACE, 1);
    desc.stencilBack = desc.stencilFront;
    desc.colorWrite = false;
    r.maskPipeline = gpu::createGraphicsPipeline(device, r.drawLayout, desc);
  }
  {
    // Pass 4: the reflected scene, depth |PV|, inside the stencil. Reflection
    // reverses orientation and open meshes are two-sided: no culling.
    Module vertex(device, spv_reflected_scene_vert);
    Module fragment(device, spv_reflected_scene_frag);
    gpu::GraphicsPipelineDesc desc = attachmentsOfReflectionTarget();
    desc.vertexShader = vertex.module;
    desc.fragmentShader = fragment.module;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthCompare = VK_COMPARE_OP_LESS;
    desc.stencilTest = true;
    desc.stencilFront = gpu::stencilState(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_KEEP, 1);
    desc.stencilBack = desc.stencilFront;
    r.reflectedPipeline = gpu::createGraphicsPipeline(device, r.drawLayout, desc);
  }
  {
    // Pass 5: the reflector again, adding its reflection; no culling, the
    // depth test keeps its frontmost surface. The depth test alone lets a
    // farther face drawn first add too: the stencil pass op raises the mask's
    // 1 so that each pixel is added once (the first face drawn there shades
    // it; the host API's composite draws the frontmost depth first instead).
    Module vertex(device, spv_reflector_surface_vert);
    Module fragment(device, spv_reflection_composite_frag);
    gpu::GraphicsPipelineDesc desc = attachmentsOfReflectionTarget();
    desc.vertexShader = vertex.module;
    desc.fragmentShader = fragment.module;
    desc.cullMode = VK_CULL_MODE_NONE;
    desc.depthCompare = VK_COMPARE_OP_LESS;
    desc.stencilTest = true;
    desc.stencilFront =
        gpu::stencilState(VK_COMPARE_OP_EQUAL, VK_STENCIL_OP_INCREMENT_AND_CLAMP, 1);
    desc.stencilBack = desc.stencilFront;
    desc.blend = gpu::BlendMode::Additive;
    r.compositePipeline = gpu::createGraphicsPipeline(device, r.drawLayout, desc);
  }
}

}  // namespace spec::reflection::detail

#include "reflection/solver/solver_pass.h"

#include <algorithm>
#include <array>

#include "engine/base/error.h"
#include "engine/gpu/barriers.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptors.h"
#include "engine/gpu/image_transfer.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/sampler.h"
#include "engine/gpu/shader_module.h"
#include "reflection/solver/reflector_cube_map.h"
#include "solver_analytic_comp.spv.h"
#include "solver_cube_map_comp.spv.h"

namespace spec::reflection {
namespace {

constexpr uint32_t kLocalSize = 64;  // local_size_x of both solver shaders

VkPipeline makePipeline(VkDevice device, VkPipelineLayout layout, VkShaderModule module, uint32_t solver,
                        uint32_t reflector, uint32_t side, bool secondImage, VkPipelineCache cache,
                        const VkAllocationCallbacks* callbacks) {
  const uint32_t constants[4] = {solver, reflector, side, secondImage ? 1u : 0u};
  const VkSpecializationMapEntry entries[4] = {{0, 0, sizeof(uint32_t)},
                                               {1, sizeof(uint32_t), sizeof(uint32_t)},
                                               {2, 2 * sizeof(uint32_t), sizeof(uint32_t)},
                                               {3, 3 * sizeof(uint32_t), sizeof(uint32_t)}};
  // The cube-map shader has no second image: its fourth entry matches no constant.
  const VkSpecializationInfo specialization{4, entries, sizeof(constants), constants};
  return gpu::createComputePipeline(device, layout, module, &specialization, "main", cache,
                                    callbacks);
}

void checkKinds(const gpu_shared::SolverParams& params) {
  if (params.kinds.x > SPEC_SOLVER_RH06 || params.kinds.y > SPEC_REFLECTOR_CUBE_MAP || params.kinds.z > SPEC_MIRROR_INSIDE)
    fail("solver pass", "unknown solver, reflector or mirror kind in SolverParams");
  if ((params.flags & SPEC_SOLVER_SECOND_IMAGE) &&
      (params.kinds.y == SPEC_REFLECTOR_CUBE_MAP || params.kinds.z != SPEC_MIRROR_INSIDE))
    fail("solver pass", "a second reflection is solved on a concave analytic mirror only");
}

bool secondImage(const gpu_shared::SolverParams& params) { return (params.flags & SPEC_SOLVER_SECOND_IMAGE) != 0; }

// The pass's slot for the variant `params` selects (checked).
template <typename Pass>
auto& pipelineFor(Pass& pass, const gpu_shared::SolverParams& params) {
  checkKinds(params);
  if (secondImage(params)) return pass.secondImage[params.kinds.y];
  return pass.pipelines[params.kinds.x][params.kinds.y][params.kinds.z];
}

}  // namespace

SolverPass createSolverPass(const gpu::Context& ctx, bool compileAll, VkPipelineCache cache) {
  const VkDevice device = ctx.device;
  SolverPass pass;
  const VkAllocationCallbacks* cb = pass.callbacks = ctx.allocationCallbacks;
  pass.cache = cache;
  const std::array<gpu::DescriptorBinding, 3> bindings = {{
      {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
      {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
  }};
  pass.analyticSetLayout = gpu::createDescriptorSetLayout(device, std::span(bindings.data(), 2), cb);
  pass.cubeMapSetLayout = gpu::createDescriptorSetLayout(device, bindings, cb);
  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(gpu_shared::SolverParams)};
  pass.analyticLayout = gpu::createPipelineLayout(device, std::span(&pass.analyticSetLayout, 1), std::span(&push, 1), cb);
  pass.cubeMapLayout = gpu::createPipelineLayout(device, std::span(&pass.cubeMapSetLayout, 1), std::span(&push, 1), cb);
  pass.maxGroupsPerDispatch = ctx.properties.limits.maxComputeWorkGroupCount[0];
  if (!compileAll) return pass;
  VkShaderModule analytic = gpu::createShaderModule(device, spv_solver_analytic_comp, cb);
  VkShaderModule cubeMap = gpu::createShaderModule(device, spv_solver_cube_map_comp, cb);
  for (uint32_t solver = 0; solver < 2; ++solver) {
    for (uint32_t side = 0; side < 2; ++side) {
      for (uint32_t reflector : {SPEC_REFLECTOR_SPHERE, SPEC_REFLECTOR_ELLIPSOID}) {
        pass.pipelines[solver][reflector][side] =
            makePipeline(device, pass.analyticLayout, analytic, solver, reflector, side, false, cache, cb);
      }
      pass.pipelines[solver][SPEC_REFLECTOR_CUBE_MAP][side] =
          makePipeline(device, pass.cubeMapLayout, cubeMap, solver, SPEC_REFLECTOR_CUBE_MAP, side,
                       false, cache, cb);
    }
  }
  for (uint32_t reflector : {SPEC_REFLECTOR_SPHERE, SPEC_REFLECTOR_ELLIPSOID})
    pass.secondImage[reflector] = makePipeline(device, pass.analyticLayout, analytic, SPEC_SOLVER_ROBUST, reflector,
                                               SPEC_MIRROR_INSIDE, true, cache, cb);
  vkDestroyShaderModule(device, analytic, cb);  // the pipelines keep what they need
  vkDestroyShaderModule(device, cubeMap, cb);
  return pass;
}

bool hasSolverPipeline(const SolverPass& pass, const gpu_shared::SolverParams& params) {
  return pipelineFor(pass, params) != VK_NULL_HANDLE;
}

void prepareSolverPipeline(VkDevice device, SolverPass& pass, const gpu_shared::SolverParams& params) {
  VkPipeline& pipeline = pipelineFor(pass, params);
  if (pipeline) return;
  const bool cube = params.kinds.y == SPEC_REFLECTOR_CUBE_MAP;
  const VkShaderModule module = cube ? gpu::createShaderModule(device, spv_solver_cube_map_comp, pass.callbacks)
                                     : gpu::createShaderModule(device, spv_solver_analytic_comp, pass.callbacks);
  try {
    pipeline = makePipeline(device, cube ? pass.cubeMapLayout : pass.analyticLayout, module, params.kinds.x,
                            params.kinds.y, params.kinds.z, secondImage(params), pass.cache, pass.callbacks);
  } catch (...) {
    vkDestroyShaderModule(device, module, pass.callbacks);
    throw;
  }
  vkDestroyShaderModule(device, module, pass.callbacks);
}

void destroySolverPass(VkDevice device, SolverPass& pass) {
  const VkAllocationCallbacks* cb = pass.callbacks;
  for (auto& bySolver : pass.pipelines) {
    for (auto& byReflector : bySolver) {
      for (VkPipeline pipeline : byReflector)
        if (pipeline) vkDestroyPipeline(device, pipeline, cb);
    }
  }
  for (VkPipeline pipeline : pass.secondImage)
    if (pipeline) vkDestroyPipeline(device, pipeline, cb);
  vkDestroyPipelineLayout(device, pass.analyticLayout, cb);
  vkDestroyPipelineLayout(device, pass.cubeMapLayout, cb);
  vkDestroyDescriptorSetLayout(device, pass.analyticSetLayout, cb);
  vkDestroyDescriptorSetLayout(device, pass.cubeMapSetLayout, cb);
  pass = {};
}

GpuReflectorCubeMap uploadReflectorCubeMap(const gpu::Context& ctx, VkCommandPool pool, const ReflectorCubeMap& cube) {
  if (cube.faceSize == 0 || cube.texels.size() != size_t(6) * cube.faceSize * cube.faceSize * 4)
    fail("cube map", "texel count does not match 6 faces of " + std::to_string(cube.faceSize) + "^2 RGBA texels");
  GpuReflectorCubeMap gpuCube;
  gpuCube.image = gpu::createCubeImage(ctx, cube.faceSize, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_SAMPLED_BIT);
  gpu::uploadImage(ctx, pool, gpuCube.image, cube.texels.data(), cube.texels.size() * sizeof(float),
                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  gpu::SamplerDesc desc;
  desc.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  desc.maxLod = 0.0f;
  gpuCube.sampler = gpu::createSampler(ctx.device, desc, ctx.allocationCallbacks);
  return gpuCube;
}

void destroyReflectorCubeMap(VkDevice device, GpuReflectorCubeMap& cube) {
  vkDestroySampler(device, cube.sampler, cube.image.source.callbacks);  // the image's, the context's
  gpu::destroyImage(device, cube.image);
  cube = {};
}

VkDescriptorPool createSolverDescriptorPool(VkDevice device, uint32_t maxBindings) {
  const std::array<VkDescriptorPoolSize, 2> sizes = {{
      {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * maxBindings},
      {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maxBindings},
  }};
  return gpu::createDescriptorPool(device, maxBindings, sizes);
}

SolverBindings bindSolverBuffers(VkDevice device, const SolverPass& pass, VkDescriptorPool pool, VkBuffer vertices,
                                 VkBuffer results, const GpuReflectorCubeMap* cube) {
  SolverBindings bindings;
  bindings.cubeMap = cube != nullptr;
  bindings.set = gpu::allocateDescriptorSet(device, pool, cube ? pass.cubeMapSetLayout : pass.analyticSetLayout);
  gpu::DescriptorWriter writer(bindings.set);
  writer.buffer(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vertices).buffer(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, results);
  if (cube)
    writer.image(2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, cube->image.view,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, cube->sampler);
  writer.update(device);
  return bindings;
}

void recordSolve(VkCommandBuffer cmd, const SolverPass& pass, const SolverBindings& bindings,
                 const gpu_shared::SolverParams& params) {
  const bool cube = params.kinds.y == SPEC_REFLECTOR_CUBE_MAP;
  if (cube != bindings.cubeMap)
    fail("solver pass", cube ? "a cube-map reflector needs bindings with a cube map"
                             : "an analytic reflector needs bindings without a cube map");
  const VkPipeline pipeline = pipelineFor(pass, params);
  if (!pipeline) fail("solver pass", "the variant of SolverParams was not compiled (prepareSolverPipeline)");
  const VkPipelineLayout layout = cube ? pass.cubeMapLayout : pass.analyticLayout;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &bindings.set, 0, nullptr);
  const uint32_t count = params.counts.x;
  const uint32_t verticesPerDispatch = pass.maxGroupsPerDispatch * kLocalSize;
  for (uint32_t first = params.counts.y; first < count; first += verticesPerDispatch) {
    gpu_shared::SolverParams chunk = params;
    chunk.counts.y = first;
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(chunk), &chunk);
    const uint32_t groups = (std::min(count - first, verticesPerDispatch) + kLocalSize - 1) / kLocalSize;
    vkCmdDispatch(cmd, groups, 1, 1);
    if (count - first <= verticesPerDispatch) break;  // no overflow of `first`
  }
}

void solveResultsBarrier(VkCommandBuffer cmd, VkBuffer results, VkPipelineStageFlags2 dstStage,
                         VkAccessFlags2 dstAccess) {
  gpu::bufferBarrier(cmd, results, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                     dstStage, dstAccess);
}

}  // namespace spec::reflection

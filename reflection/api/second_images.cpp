#include "reflection/api/second_images.h"

#include "engine/gpu/barriers.h"
#include "reflection/api/frame_plan.h"
#include "shared/solver_types.h"

namespace spec::reflection::api {

void addSecondImages(const SpecularContext_T& c, FramePlan& plan) {
  if (!c.desc.severalReflections) return;
  const uint32_t entries = uint32_t(plan.reflectors.size());
  for (uint32_t r = 0; r < entries; ++r) {
    PlannedReflector& x = plan.reflectors[r];
    if (!x.onScreen || x.cubeMap || x.params.kinds.z != SPEC_MIRROR_INSIDE) continue;
    x.params.flags |= SPEC_SOLVER_SADDLE_REFLECTS;
    PlannedReflector second = x;
    second.firstImage = r;
    second.params.flags |= SPEC_SOLVER_SECOND_IMAGE;
    plan.reflectors.push_back(second);
  }
}

std::vector<uint32_t> secondImagesOf(const FramePlan& plan, uint32_t first) {
  std::vector<uint32_t> seconds;
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r)
    if (plan.reflectors[r].firstImage == first) seconds.push_back(r);
  return seconds;
}

void recordSecondImageSolves(VkCommandBuffer cmd, const SpecularContext_T& c, const FramePlan& plan,
                             const SolvedRuns& runs, const SolveWhere& solveWhere) {
  const FrameSlot& slot = c.slots[plan.slotIndex];
  const auto solvesNow = [](const PlannedReflector& x) { return x.secondImage() && x.solvesNow(); };
  bool any = false;
  for (uint32_t r = 0; r < plan.reflectors.size(); ++r) {
    const PlannedReflector& x = plan.reflectors[r];
    if (!solvesNow(x)) continue;
    if (!any)
      gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    any = true;
    constexpr VkDeviceSize kResult = sizeof(gpu_shared::SolverResult);
    std::vector<VkBufferCopy> copies;
    for (const auto& [first, end] : runs(x)) copies.push_back({first * kResult, first * kResult, (end - first) * kResult});
    if (!copies.empty())
      vkCmdCopyBuffer(cmd, slot.reflectors[x.firstImage].results.buffer, slot.reflectors[r].results.buffer,
                      uint32_t(copies.size()), copies.data());
  }
  if (!any) return;
  gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                     VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  solveWhere(solvesNow, 0, 0);
}

}  // namespace spec::reflection::api

#pragma once
// GPU time per named pass from timestamp queries. Per frame: reset (outside
// rendering), then beginPass/endPass around each pass, submit, wait, and read.
//   resetTimestamps(cmd, queries);
//   uint32_t solve = beginPass(cmd, queries, "solve"); ...; endPass(cmd, queries, solve);
//   ... submit and wait ...
//   for (const PassTime& t : readTimestamps(device, queries)) ...
#include <cstdint>
#include <string>
#include <vector>

#include "engine/gpu/vulkan_api.h"

namespace spec::gpu {

struct Context;

struct TimestampQueries {
  VkQueryPool pool = VK_NULL_HANDLE;
  uint32_t maxPasses = 0;
  std::vector<std::string> passNames;  // passes begun since the last reset
  std::vector<bool> passEnded;         // per pass: endPass was recorded
  double periodNs = 1.0;               // VkPhysicalDeviceLimits::timestampPeriod
  uint64_t validMask = ~0ull;          // from the queue family's timestampValidBits
};

struct PassTime {
  std::string name;
  double milliseconds;
};

// Throws spec::Error when the queue family has no timestamps or maxPasses is 0.
TimestampQueries createTimestampQueries(const Context& ctx, uint32_t maxPasses);
void destroyTimestampQueries(VkDevice device, TimestampQueries& queries);

// Resets every query and forgets the pass names; record it before the passes.
void resetTimestamps(VkCommandBuffer cmd, TimestampQueries& queries);
// Returns the pass index for endPass; throws spec::Error past maxPasses.
uint32_t beginPass(VkCommandBuffer cmd, TimestampQueries& queries, const std::string& name);
void endPass(VkCommandBuffer cmd, TimestampQueries& queries, uint32_t pass);

// Durations of the passes begun since the last reset, in begin order; waits
// for the results (call after the submission's fence). Throws spec::Error for
// a pass that was begun but not ended (its query would never be written).
std::vector<PassTime> readTimestamps(VkDevice device, const TimestampQueries& queries);

// readTimestamps with passes of the same name added together, in first-seen
// order (a pass recorded once per reflector reports one total).
std::vector<PassTime> readTimestampTotals(VkDevice device, const TimestampQueries& queries);

// end - begin in milliseconds, for timestamps that count modulo 2^validBits
// (validMask = 2^validBits - 1): a counter that wrapped once still gives the
// right interval.
double elapsedMilliseconds(uint64_t beginTicks, uint64_t endTicks, uint64_t validMask,
                           double periodNs);

}  // namespace spec::gpu

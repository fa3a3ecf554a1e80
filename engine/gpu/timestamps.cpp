#include "engine/gpu/timestamps.h"

#include <algorithm>

#include "engine/base/error.h"
#include "engine/gpu/check.h"
#include "engine/gpu/context.h"

namespace spec::gpu {

TimestampQueries createTimestampQueries(const Context& ctx, uint32_t maxPasses) {
  if (maxPasses == 0) fail("createTimestampQueries", "maxPasses is 0");
  if (ctx.timestampValidBits == 0)
    fail("createTimestampQueries", std::string("queue family of '") +
                                       ctx.properties.deviceName + "' has no timestamps");
  TimestampQueries queries;
  queries.maxPasses = maxPasses;
  queries.periodNs = ctx.properties.limits.timestampPeriod;
  queries.validMask =
      ctx.timestampValidBits >= 64 ? ~0ull : (1ull << ctx.timestampValidBits) - 1ull;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * maxPasses;  // begin and end of each pass
  VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &queries.pool));
  return queries;
}

void destroyTimestampQueries(VkDevice device, TimestampQueries& queries) {
  if (queries.pool) vkDestroyQueryPool(device, queries.pool, nullptr);
  queries = {};
}

void resetTimestamps(VkCommandBuffer cmd, TimestampQueries& queries) {
  vkCmdResetQueryPool(cmd, queries.pool, 0, 2 * queries.maxPasses);
  queries.passNames.clear();
  queries.passEnded.clear();
}

// Both timestamps use ALL_COMMANDS: each is written once every earlier command
// has completed, so a pass's interval holds its own work and not the tail of
// the previous pass (at the price of a drain between passes).
uint32_t beginPass(VkCommandBuffer cmd, TimestampQueries& queries, const std::string& name) {
  const auto pass = uint32_t(queries.passNames.size());
  if (pass >= queries.maxPasses)
    fail("beginPass", "pass '" + name + "' exceeds the " + std::to_string(queries.maxPasses) +
                          " passes the queries were created for");
  queries.passNames.push_back(name);
  queries.passEnded.push_back(false);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries.pool, 2 * pass);
  return pass;
}

void endPass(VkCommandBuffer cmd, TimestampQueries& queries, uint32_t pass) {
  if (pass >= queries.passNames.size())
    fail("endPass", "pass " + std::to_string(pass) + " was not begun");
  if (queries.passEnded[pass])
    fail("endPass", "pass '" + queries.passNames[pass] + "' was already ended");
  queries.passEnded[pass] = true;
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries.pool, 2 * pass + 1);
}

std::vector<PassTime> readTimestamps(VkDevice device, const TimestampQueries& queries) {
  const auto count = uint32_t(queries.passNames.size());
  std::vector<PassTime> times;
  if (count == 0) return times;
  for (uint32_t i = 0; i < count; ++i)
    if (!queries.passEnded[i])
      fail("readTimestamps", "pass '" + queries.passNames[i] + "' was begun but not ended");
  std::vector<uint64_t> ticks(2 * count);
  VK_CHECK(vkGetQueryPoolResults(device, queries.pool, 0, 2 * count,
                                 ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  for (uint32_t i = 0; i < count; ++i) {
    times.push_back({queries.passNames[i], elapsedMilliseconds(ticks[2 * i], ticks[2 * i + 1],
                                                               queries.validMask,
                                                               queries.periodNs)});
  }
  return times;
}

std::vector<PassTime> readTimestampTotals(VkDevice device, const TimestampQueries& queries) {
  std::vector<PassTime> totals;
  for (const PassTime& time : readTimestamps(device, queries)) {
    auto same = std::find_if(totals.begin(), totals.end(), [&](const PassTime& t) { return t.name == time.name; });
    if (same == totals.end()) totals.push_back(time);
    else same->milliseconds += time.milliseconds;
  }
  return totals;
}

double elapsedMilliseconds(uint64_t beginTicks, uint64_t endTicks, uint64_t validMask,
                           double periodNs) {
  // Unsigned subtraction, then the mask: exact across one wrap of the counter.
  const uint64_t elapsed = (endTicks - beginTicks) & validMask;
  return double(elapsed) * periodNs * 1e-6;
}

}  // namespace spec::gpu

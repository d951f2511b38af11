#include "gpu/timestamps.h"
#include "gpu/device_commands.h"

#include "core/check.h"

namespace salamander::gpu {

GpuTimer::GpuTimer(GpuContext& context, std::uint32_t framesInFlight, std::uint32_t maxPasses)
    : context_(context), enabled_(context.capabilities().timestamps), maxPasses_(maxPasses) {
  slots_.resize(framesInFlight);
  if (!enabled_) return;
  for (std::uint32_t slot = 0; slot < framesInFlight; ++slot) {
    VkQueryPoolCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
        .queryType = VK_QUERY_TYPE_TIMESTAMP,
        .queryCount = maxPasses * 2,
    };
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
    context.setName(pool, VK_OBJECT_TYPE_QUERY_POOL, "pass timestamps " + std::to_string(slot));
    slots_[slot].pool = UniqueQueryPool(context, pool, vkDestroyQueryPool);
  }
}

void GpuTimer::collect(std::uint32_t slot) {
  Slot& data = slots_[slot];
  if (!data.pending || data.used == 0) return;
  std::vector<std::uint64_t> values(data.used * 2u);
  // The slot's submission has completed (the caller waited for it), so WAIT is not needed.
  const VkResult result = vkGetQueryPoolResults(context_.device(), data.pool.get(), 0, data.used * 2,
                                                values.size() * sizeof(std::uint64_t), values.data(),
                                                sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT);
  data.pending = false;
  if (result != VK_SUCCESS) return;
  const std::uint64_t mask = context_.capabilities().timestampValidBits >= 64
                                 ? ~0ull
                                 : ((1ull << context_.capabilities().timestampValidBits) - 1);
  lastResults_.clear();
  for (std::uint32_t pass = 0; pass < data.used; ++pass) {
    const std::uint64_t begin = values[pass * 2] & mask;
    const std::uint64_t end = values[pass * 2 + 1] & mask;
    const double nanoseconds = static_cast<double>((end - begin) & mask) * context_.capabilities().timestampPeriodNs;
    lastResults_.push_back({data.names[pass], nanoseconds * 1e-6});
  }
}

void GpuTimer::beginFrame(VkCommandBuffer commandBuffer, std::uint32_t slot) {
  current_ = slot;
  if (!enabled_) return;
  collect(slot);
  Slot& data = slots_[slot];
  data.used = 0;
  data.names.clear();
  vkCmdResetQueryPool(commandBuffer, data.pool.get(), 0, maxPasses_ * 2);
  data.pending = true;
}

void GpuTimer::beginPass(VkCommandBuffer commandBuffer, const std::string& name) {
  if (!enabled_) return;
  Slot& data = slots_[current_];
  SALAMANDER_CHECK(data.used < maxPasses_, "more passes than the timer has queries for");
  data.names.push_back(name);
  gpu::deviceCommands().writeTimestamp2(commandBuffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, data.pool.get(), data.used * 2);
}

void GpuTimer::endPass(VkCommandBuffer commandBuffer) {
  if (!enabled_) return;
  Slot& data = slots_[current_];
  gpu::deviceCommands().writeTimestamp2(commandBuffer, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, data.pool.get(), data.used * 2 + 1);
  ++data.used;
}

}  // namespace salamander::gpu

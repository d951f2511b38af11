#include "frame/frame_ring.h"

#include "core/check.h"

namespace salamander::frame {

FrameRing::FrameRing(gpu::GpuContext& context, std::uint32_t framesInFlight) : context_(context) {
  SALAMANDER_CHECK(framesInFlight >= 1, "at least one frame in flight");
  for (std::uint32_t index = 0; index < framesInFlight; ++index) {
    Slot slot;
    VkCommandPoolCreateInfo poolInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
        .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
        .queueFamilyIndex = context.queueFamily(),
    };
    VkCommandPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
    context.setName(pool, VK_OBJECT_TYPE_COMMAND_POOL, "frame pool " + std::to_string(index));
    slot.pool = gpu::UniqueCommandPool(context, pool, vkDestroyCommandPool);
    VkCommandBufferAllocateInfo allocateInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
        .commandPool = pool,
        .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
        .commandBufferCount = 1,
    };
    VK_CHECK(vkAllocateCommandBuffers(context.device(), &allocateInfo, &slot.commandBuffer));
    context.setName(slot.commandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER, "frame commands " + std::to_string(index));
    slots_.push_back(std::move(slot));
  }
}

FrameRing::Frame FrameRing::begin() {
  const std::uint32_t slotIndex = static_cast<std::uint32_t>(frameIndex_ % slots_.size());
  Slot& slot = slots_[slotIndex];
  context_.waitFor(slot.completionValue);
  context_.collectGarbage();
  VK_CHECK(vkResetCommandPool(context_.device(), slot.pool.get(), 0));
  VkCommandBufferBeginInfo beginInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
      .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
  };
  VK_CHECK(vkBeginCommandBuffer(slot.commandBuffer, &beginInfo));
  return {slot.commandBuffer, slotIndex, frameIndex_++};
}

std::uint64_t FrameRing::submit(const Frame& frame, const std::vector<VkSemaphoreSubmitInfo>& waits,
                                const std::vector<VkSemaphoreSubmitInfo>& signals) {
  VK_CHECK(vkEndCommandBuffer(frame.commandBuffer));
  const std::uint64_t value = context_.submit({frame.commandBuffer}, waits, signals, "frame");
  slots_[frame.slot].completionValue = value;
  return value;
}

void FrameRing::waitAll() const {
  for (const Slot& slot : slots_) context_.waitFor(slot.completionValue);
}

}  // namespace salamander::frame

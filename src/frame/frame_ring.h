// Frames in flight: one command pool + command buffer per slot. begin() waits (on the context's timeline)
// until the slot's previous submission has completed, so everything that slot owns (its command buffer,
// uniform buffers, timestamp queries) may be reused; the CPU runs at most `framesInFlight` frames ahead.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/resources.h"

namespace salamander::frame {

class FrameRing {
 public:
  FrameRing(gpu::GpuContext& context, std::uint32_t framesInFlight);

  struct Frame {
    VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
    std::uint32_t slot = 0;
    std::uint64_t index = 0;  // frames begun before this one
  };

  Frame begin();
  // Ends the command buffer and submits it; returns the timeline value that marks its completion.
  std::uint64_t submit(const Frame& frame, const std::vector<VkSemaphoreSubmitInfo>& waits,
                       const std::vector<VkSemaphoreSubmitInfo>& signals);
  // Waits for every submitted frame.
  void waitAll() const;
  [[nodiscard]] std::uint32_t framesInFlight() const { return static_cast<std::uint32_t>(slots_.size()); }

 private:
  struct Slot {
    gpu::UniqueCommandPool pool;
    VkCommandBuffer commandBuffer = VK_NULL_HANDLE;
    std::uint64_t completionValue = 0;
  };
  gpu::GpuContext& context_;
  std::vector<Slot> slots_;
  std::uint64_t frameIndex_ = 0;
};

}  // namespace salamander::frame

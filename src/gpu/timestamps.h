// GPU timestamps per pass, one query pool per frame in flight. Results of a frame are read when its
// slot comes round again (after the frame's wait), so reading never stalls the GPU.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frame/render_graph.h"
#include "gpu/resources.h"

namespace salamander::gpu {

struct PassTime {
  std::string name;
  double milliseconds = 0.0;
};

class GpuTimer final : public frame::PassTimer {
 public:
  GpuTimer(GpuContext& context, std::uint32_t framesInFlight, std::uint32_t maxPasses = 64);

  // Starts recording timestamps for frame slot `slot` into `commandBuffer`. The slot's previous
  // submission must have completed; its results become available through lastResults().
  void beginFrame(VkCommandBuffer commandBuffer, std::uint32_t slot);
  void beginPass(VkCommandBuffer commandBuffer, const std::string& name) override;
  void endPass(VkCommandBuffer commandBuffer) override;

  // Per-pass times of the most recently completed frame whose results were collected (empty at first).
  [[nodiscard]] const std::vector<PassTime>& lastResults() const { return lastResults_; }
  [[nodiscard]] bool enabled() const { return enabled_; }

 private:
  void collect(std::uint32_t slot);
  struct Slot {
    UniqueQueryPool pool;
    std::vector<std::string> names;
    std::uint32_t used = 0;
    bool pending = false;
  };
  GpuContext& context_;
  bool enabled_ = false;
  std::uint32_t maxPasses_;
  std::vector<Slot> slots_;
  std::uint32_t current_ = 0;
  std::vector<PassTime> lastResults_;
};

}  // namespace salamander::gpu

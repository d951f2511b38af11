// The last N frames' times for the overlay's graphs: frame-to-frame CPU time (what FPS is made of) and
// the GPU time of every pass (gpu::GpuTimer results, which lag the CPU by the frames in flight). Series
// are kept in chronological order, ready for ImGui::PlotLines.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gpu/timestamps.h"

namespace salamander::ui {

class FrameHistory {
 public:
  explicit FrameHistory(std::size_t capacity = 240) : capacity_(capacity) {}

  void addCpuFrame(double milliseconds);
  // One completed frame's pass times. A pass missing from a frame records 0 for it.
  void addGpuFrame(const std::vector<gpu::PassTime>& passes);

  struct Series {
    std::string name;
    std::vector<float> milliseconds;
  };
  [[nodiscard]] const std::vector<float>& cpuFrameMs() const { return cpuFrameMs_; }
  [[nodiscard]] const std::vector<float>& gpuFrameMs() const { return gpuFrameMs_; }  // sum over passes
  [[nodiscard]] const std::vector<Series>& passes() const { return passes_; }          // first-seen order
  [[nodiscard]] const std::vector<gpu::PassTime>& lastGpuFrame() const { return lastGpuFrame_; }
  // Mean CPU frame time over the last `frames` frames (0 when empty).
  [[nodiscard]] double meanCpuFrameMs(std::size_t frames = 60) const;

 private:
  void push(std::vector<float>& series, float value) const;
  std::size_t capacity_;
  std::vector<float> cpuFrameMs_;
  std::vector<float> gpuFrameMs_;
  std::vector<Series> passes_;
  std::vector<gpu::PassTime> lastGpuFrame_;
};

}  // namespace salamander::ui

#include "ui/frame_history.h"

#include <algorithm>

namespace salamander::ui {

void FrameHistory::push(std::vector<float>& series, float value) const {
  if (series.size() >= capacity_) series.erase(series.begin(), series.begin() + (series.size() - capacity_ + 1));
  series.push_back(value);
}

void FrameHistory::addCpuFrame(double milliseconds) { push(cpuFrameMs_, static_cast<float>(milliseconds)); }

void FrameHistory::addGpuFrame(const std::vector<gpu::PassTime>& passes) {
  if (passes.empty()) return;
  lastGpuFrame_ = passes;
  double total = 0.0;
  for (const gpu::PassTime& pass : passes) {
    total += pass.milliseconds;
    auto found = std::find_if(passes_.begin(), passes_.end(), [&](const Series& series) { return series.name == pass.name; });
    if (found == passes_.end()) {
      // A pass that appears late starts with zeros so that every series lines up with gpuFrameMs().
      passes_.push_back({pass.name, std::vector<float>(gpuFrameMs_.size(), 0.0f)});
    }
  }
  push(gpuFrameMs_, static_cast<float>(total));
  for (Series& series : passes_) {
    double value = 0.0;
    for (const gpu::PassTime& pass : passes) {
      if (pass.name == series.name) value += pass.milliseconds;
    }
    push(series.milliseconds, static_cast<float>(value));
  }
}

double FrameHistory::meanCpuFrameMs(std::size_t frames) const {
  const std::size_t count = std::min(frames, cpuFrameMs_.size());
  if (count == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t index = cpuFrameMs_.size() - count; index < cpuFrameMs_.size(); ++index) sum += cpuFrameMs_[index];
  return sum / static_cast<double>(count);
}

}  // namespace salamander::ui

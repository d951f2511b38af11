#include "stats/frame_statistics.h"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

namespace salamander::stats {

Summary summarize(std::vector<double> values) {
  Summary summary;
  if (values.empty()) return summary;
  std::sort(values.begin(), values.end());
  auto at = [&](double quantile) {
    const std::size_t index = static_cast<std::size_t>(quantile * static_cast<double>(values.size() - 1) + 0.5);
    return values[std::min(index, values.size() - 1)];
  };
  summary.minimum = values.front();
  summary.maximum = values.back();
  summary.median = at(0.5);
  summary.p95 = at(0.95);
  summary.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  summary.samples = values.size();
  return summary;
}

void FrameStatistics::addGpuFrame(const std::vector<gpu::PassTime>& passes) {
  if (passes.empty()) return;
  double total = 0.0;
  for (const gpu::PassTime& pass : passes) {
    if (!passMs_.count(pass.name)) passOrder_.push_back(pass.name);
    passMs_[pass.name].push_back(pass.milliseconds);
    total += pass.milliseconds;
  }
  gpuFrameMs_.push_back(total);
}

void FrameStatistics::addCpuFrameMs(double milliseconds) { cpuFrameMs_.push_back(milliseconds); }

void FrameStatistics::clear() {
  passOrder_.clear();
  passMs_.clear();
  gpuFrameMs_.clear();
  cpuFrameMs_.clear();
}

std::vector<std::pair<std::string, Summary>> FrameStatistics::passSummaries() const {
  std::vector<std::pair<std::string, Summary>> summaries;
  for (const std::string& name : passOrder_) summaries.emplace_back(name, summarize(passMs_.at(name)));
  return summaries;
}

Summary FrameStatistics::gpuFrameSummary() const { return summarize(gpuFrameMs_); }

std::string FrameStatistics::formatTable() const {
  std::string text = fmt::format("  {:<26} {:>9} {:>9} {:>9} {:>9}\n", "GPU pass (ms)", "min", "median", "p95", "max");
  auto row = [&](const std::string& name, const Summary& summary) {
    text += fmt::format("  {:<26} {:>9.3f} {:>9.3f} {:>9.3f} {:>9.3f}\n", name, summary.minimum, summary.median,
                        summary.p95, summary.maximum);
  };
  for (const auto& [name, summary] : passSummaries()) row(name, summary);
  row("GPU frame (sum)", gpuFrameSummary());
  row("CPU frame", cpuFrameSummary());
  return text;
}

}  // namespace salamander::stats

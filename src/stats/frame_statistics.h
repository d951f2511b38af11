// Per-pass GPU times and CPU frame times over many frames, summarised as min/median/p95/max; printed as a
// table and written as JSON (--stats, bench).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gpu/timestamps.h"

namespace salamander::stats {

struct Summary {
  double minimum = 0.0;
  double median = 0.0;
  double p95 = 0.0;
  double maximum = 0.0;
  double mean = 0.0;
  std::size_t samples = 0;
};

Summary summarize(std::vector<double> values);

class FrameStatistics {
 public:
  void addGpuFrame(const std::vector<gpu::PassTime>& passes);
  void addCpuFrameMs(double milliseconds);
  void clear();

  [[nodiscard]] std::vector<std::pair<std::string, Summary>> passSummaries() const;  // in first-seen pass order
  [[nodiscard]] Summary gpuFrameSummary() const;  // sum of passes per frame
  [[nodiscard]] Summary cpuFrameSummary() const { return summarize(cpuFrameMs_); }
  [[nodiscard]] std::string formatTable() const;

 private:
  std::vector<std::string> passOrder_;
  std::map<std::string, std::vector<double>> passMs_;
  std::vector<double> gpuFrameMs_;
  std::vector<double> cpuFrameMs_;
};

}  // namespace salamander::stats

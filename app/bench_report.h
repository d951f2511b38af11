// The benchmark's Google-Benchmark-compatible JSON: every GPU pass, the GPU frame (sum of passes) and the
// CPU frame of one `salamander bench` configuration, written through Google Benchmark's own JSONReporter
// so that its tools (compare.py) read it. We do not let Google Benchmark time anything: frames are timed
// by GPU timestamps (stats::FrameStatistics) and each entry is reported with manual time. Per entry:
//   name   salamander/<scene>/<W>x<H>/lights:<N>/<fragment|compute>/<pass>
//   an iteration run (iterations = measured frames, real_time = the mean) and aggregates "median", "p95",
//   "min", "max", all in milliseconds; cpu_time of the "frame" entry is CPU thread time per frame.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"
#include "stats/frame_statistics.h"

namespace salamander::app {

struct BenchEntry {
  std::string pass;  // a pass name, "frame" (GPU, sum of passes) or "cpu frame"
  stats::Summary gpuMs;
  double cpuMs = 0.0;  // CPU thread time per frame (the "frame" entry), else 0
};

struct BenchConfiguration {
  std::string scene;  // short label, e.g. "Sponza-bench" or "stress-DamagedHelmet-16"
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint32_t lights = 0;
  std::string lighting;  // "fragment" or "compute"
};

// "salamander/<scene>/<W>x<H>/lights:<N>/<lighting>/<pass>"
std::string benchmarkName(const BenchConfiguration& configuration, const std::string& pass);

// Writes the entries to `path` as Google Benchmark JSON (context: host, CPU, date; plus "salamander_device").
Status writeGoogleBenchmarkJson(const BenchConfiguration& configuration, const std::vector<BenchEntry>& entries,
                                const std::string& device, const std::string& path);

}  // namespace salamander::app

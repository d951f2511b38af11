// The statistics summary of a run: printed as a table at exit (headless, bench) and written as JSON
// (--stats): device, driver, resolution, scene, per-pass GPU ms, CPU frame ms, load times, memory.
#pragma once

#include <string>

#include "app/options.h"
#include "app/scene_setup.h"
#include "gpu/context.h"
#include "stats/frame_statistics.h"

namespace salamander::app {

struct RunReport {
  const gpu::GpuContext* context = nullptr;
  const Options* options = nullptr;
  const LoadedScene* scene = nullptr;
  const stats::FrameStatistics* frames = nullptr;
  std::size_t lightCount = 0;
  unsigned long long renderTargetBytes = 0;
  const char* lightingPath = "compute";  // "compute" or "fragment", as rendered
  const char* gbufferPath = "raster";    // "raster" or "visibility", as rendered (the last frame)
  const char* cameraPath = nullptr;      // bench: "sway", "orbit", "flythrough (nave)" or "flythrough (orbit)"
};

std::string formatReport(const RunReport& report);
Status writeReportJson(const RunReport& report, const std::string& path);

}  // namespace salamander::app

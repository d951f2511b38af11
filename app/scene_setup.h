// 1 LOAD + 2 UPLOAD for the application: the scene (file or built-in) and the environment (file or
// procedural sky), loaded, uploaded and baked, with the timing of each step.
#pragma once

#include <memory>

#include "app/options.h"
#include "core/result.h"
#include "passes/ibl_bake/environment.h"
#include "scene/cpu_scene.h"
#include "scene/hdr_image.h"
#include "upload/gpu_scene.h"

namespace salamander::app {

struct LoadTimes {
  double sceneParseMs = 0.0;
  double sceneDecodeMs = 0.0;
  double sceneProcessMs = 0.0;
  double uploadMs = 0.0;
  double environmentLoadMs = 0.0;
  passes::EnvironmentTimings environmentBake;
  double totalMs = 0.0;
};

struct LoadedScene {
  scene::CpuScene cpu;
  upload::GpuScene gpu;
  passes::Environment environment;
  LoadTimes times;
  bool builtIn = false;
};

Result<scene::CpuScene> loadCpuScene(const Options& options);
Result<scene::HdrImage> loadPanorama(const Options& options);
passes::EnvironmentSettings environmentSettingsFor(const Options& options, bool isLavapipe);
Result<std::unique_ptr<LoadedScene>> loadScene(gpu::GpuContext& context, const Options& options);

// The render settings a run starts with: the CLI's, plus the scene's sun (its first directional light)
// unless --sun was given, and the built-in scene's exposure.
// `device` picks the lighting path where --lighting is not given: tiled compute, except on lavapipe,
// whose compute path grows the host by ~0.8 MiB a frame (a driver issue, docs/PERF.md): fragment there.
renderer::RenderSettings initialSettings(const Options& options, const LoadedScene& scene,
                                         const gpu::DeviceCapabilities& device);

}  // namespace salamander::app

// 1 LOAD + 2 UPLOAD for the application: the scene (file or built-in) and the environment (file or
// procedural sky), loaded, uploaded and baked, with the timing of each step.
#pragma once

#include <memory>

#include "app/options.h"
#include "core/result.h"
#include "passes/ibl_bake/environment.h"
#include "renderer/camera.h"
#include "scene/cpu_scene.h"
#include "scene/hdr_image.h"
#include "scene/scene_animation.h"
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
  scene::CpuScene cpu;  // posed at the current animation time (restBounds: its bounds at rest)
  upload::GpuScene gpu;
  passes::Environment environment;
  LoadTimes times;
  bool builtIn = false;
  // Animation (issue 14): the animations --animation chose, posing `cpu`; uploaded already posed at
  // --time. A frame at another time calls setAnimationTime() before it is built.
  scene::SceneAnimator animator;
  double animationTime = 0.0;
  scene::Bounds restBounds;  // the automatic camera frames the rest pose, as the Sample Viewer does

  // Poses cpu at `seconds` and hands the draws' new transforms to gpu (CPU only, see GpuScene); nothing
  // for a scene that does not move.
  void setAnimationTime(double seconds);
  // CPU milliseconds of each setAnimationTime() that posed something (evaluation, hierarchy, joints, weights,
  // bounds, the GPU scene's CPU copies): what --stats and bench report as the animation's CPU cost.
  std::vector<double> poseMilliseconds;
};

Result<scene::CpuScene> loadCpuScene(const Options& options);
Result<scene::HdrImage> loadPanorama(const Options& options);
passes::EnvironmentSettings environmentSettingsFor(const Options& options, bool isLavapipe);
Result<std::unique_ptr<LoadedScene>> loadScene(gpu::GpuContext& context, const Options& options);
// The animations --animation chose for `scene` and the scene posed at --time (before its upload): sets
// loaded.animator, animationTime and restBounds. An error for an unknown name or index.
Status prepareAnimation(LoadedScene& loaded, const Options& options);

// The camera a run starts with: --camera, else the scene's first camera, else the automatic framing of the
// rest pose (so that every --time of a model shares it, as in the Sample Viewer).
Result<renderer::CameraState> initialCamera(const Options& options, const LoadedScene& scene);

// The render settings a run starts with: the CLI's, plus the scene's sun (its first directional light)
// unless --sun was given, and the built-in scene's exposure.
// `device` picks the lighting path where --lighting is not given: tiled compute, except on lavapipe,
// whose compute path grows the host by ~0.8 MiB a frame (a driver issue, docs/PERF.md): fragment there.
renderer::RenderSettings initialSettings(const Options& options, const LoadedScene& scene,
                                         const gpu::DeviceCapabilities& device);

}  // namespace salamander::app

#include "app/scene_setup.h"

#include <chrono>
#include <cmath>

#include "core/log.h"
#include "scene/default_scene.h"
#include "scene/gltf_loader.h"

namespace salamander::app {

namespace {
double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

Result<scene::CpuScene> loadCpuScene(const Options& options) {
  if (options.scenePath.empty()) return scene::makeDefaultScene();
  // Only uploaded: cached textures may stay on disk until the uploader reads them (GltfLoadOptions).
  scene::GltfLoadOptions load{.keepCachedPixelsOnDisk = true};
  load.variant = options.variant;
  return scene::loadGltf(options.scenePath, load);
}

Result<scene::HdrImage> loadPanorama(const Options& options) {
  if (options.environmentPath.empty()) return scene::makeProceduralSky(glm::normalize(glm::vec3(0.4f, 0.6f, 0.5f)));
  return scene::loadHdr(options.environmentPath);
}

passes::EnvironmentSettings environmentSettingsFor(const Options& options, bool /*isLavapipe*/) {
  passes::EnvironmentSettings settings;
  if (options.environmentSize > 0) {
    settings.cubeSize = options.environmentSize;
    settings.prefilteredSize = std::max(16u, options.environmentSize / 2);
  }
  return settings;
}

void LoadedScene::setAnimationTime(double seconds) {
  animationTime = seconds;
  if (!animator.moves()) return;
  const auto start = std::chrono::steady_clock::now();
  animator.apply(cpu, seconds);
  gpu.updateTransforms(cpu);
  if (!animator.deformationLayout().empty()) gpu.updateDeformation(animator.deformationFrame());
  poseMilliseconds.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

Status prepareAnimation(LoadedScene& loaded, const Options& options) {
  loaded.restBounds = loaded.cpu.bounds;
  auto selected = scene::selectAnimations(loaded.cpu.animations, options.animation);
  if (!selected) return makeError("{}: {}", options.scenePath.empty() ? "built-in scene" : options.scenePath,
                                  selected.error().message);
  loaded.animator = scene::SceneAnimator::create(loaded.cpu, std::move(selected).value());
  loaded.animationTime = options.animationTime;
  loaded.animator.apply(loaded.cpu, options.animationTime);
  if (!loaded.cpu.animations.empty()) {
    log::info("animation: {} of {} animations playing, {} animated nodes, {} moving instances, {} skins, pose at {} s",
              loaded.animator.activeAnimations().size(), loaded.cpu.animations.size(),
              loaded.animator.animatedNodeCount(), loaded.animator.movingInstances().size(), loaded.cpu.skins.size(),
              options.animationTime);
  }
  return success();
}

Result<std::unique_ptr<LoadedScene>> loadScene(gpu::GpuContext& context, const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  auto loaded = std::make_unique<LoadedScene>();
  auto cpu = loadCpuScene(options);
  if (!cpu) return cpu.error();
  loaded->cpu = std::move(cpu).value();
  scene::ensureMeshlets(loaded->cpu);  // the built-in scenes' (a glTF file's are made at load and cached)
  loaded->builtIn = options.scenePath.empty();
  for (const std::string& warning : loaded->cpu.warnings) log::warn("{}", warning);
  loaded->times.sceneParseMs = loaded->cpu.timings.parseMs;
  loaded->times.sceneDecodeMs = loaded->cpu.timings.decodeMs;
  loaded->times.sceneProcessMs = loaded->cpu.timings.processMs;

  SALAMANDER_TRY(prepareAnimation(*loaded, options));

  auto gpu = upload::GpuScene::upload(context, loaded->cpu,
                                      {.sampleViewerFiltering = options.sampleViewer,
                                       .movingInstances = loaded->animator.movingInstances(),
                                       .deformation = &loaded->animator.deformationFrame()});
  if (!gpu) return gpu.error();
  loaded->gpu = std::move(gpu).value();
  loaded->times.uploadMs = loaded->gpu.timings.uploadMs;

  const auto environmentStart = std::chrono::steady_clock::now();
  auto panorama = loadPanorama(options);
  if (!panorama) return panorama.error();
  loaded->times.environmentLoadMs = millisecondsSince(environmentStart);
  auto environment = passes::bakeEnvironment(context, *panorama,
                                             environmentSettingsFor(options, context.capabilities().isLavapipe));
  if (!environment) return environment.error();
  loaded->environment = std::move(environment).value();
  loaded->times.environmentBake = loaded->environment.timings;
  loaded->times.totalMs = millisecondsSince(start);
  return loaded;
}

Result<renderer::CameraState> initialCamera(const Options& options, const LoadedScene& scene) {
  const scene::Bounds& bounds = scene.restBounds.valid() ? scene.restBounds : scene.cpu.bounds;
  if (!options.camera.empty()) return renderer::parseCamera(options.camera, scene.cpu);
  if (!scene.cpu.cameras.empty()) return renderer::fromSceneCamera(scene.cpu.cameras.front(), bounds);
  return renderer::frameBounds(bounds, glm::radians(45.0f));
}

renderer::RenderSettings initialSettings(const Options& options, const LoadedScene& scene,
                                         const gpu::DeviceCapabilities& device) {
  renderer::RenderSettings settings = options.settings;
  if (!options.lightingGiven) {
    settings.lighting = device.isLavapipe ? renderer::LightingPath::Fragment : renderer::LightingPath::Compute;
  }
  // Like the lighting: lavapipe keeps the rasterized G-buffer by default (its compute passes are slower to
  // compile and, as docs/PERF.md shows for the lighting, grow the host); the visibility path stays tested
  // there through --gbuffer visibility (GBufferPathsTest).
  if (!options.gbufferGiven) {
    settings.gbuffer = device.isLavapipe ? renderer::GBufferPath::Raster : renderer::GBufferPath::Visibility;
  }
  // And the shadow cache is off there unless asked for (--shadow-cache on): lavapipe grows the process by
  // ~18 MiB over the first few hundred frames of varying cascade subsets before levelling off (docs/PERF.md).
  if (!options.shadowCacheGiven) settings.shadowCache = !device.isLavapipe;
  if (options.sun) {
    settings.sun = *options.sun;
  } else {
    for (const scene::Light& light : scene.cpu.lights) {
      if (light.type != scene::LightType::Directional) continue;
      const glm::vec3 towards = -glm::normalize(light.direction);
      settings.sun.azimuthDegrees = glm::degrees(std::atan2(towards.x, towards.z));
      settings.sun.elevationDegrees = glm::degrees(std::asin(std::clamp(towards.y, -1.0f, 1.0f)));
      settings.sun.illuminanceLux = light.intensity;
      settings.sun.color = light.color;
      break;
    }
  }
  if (options.sunOff) settings.sun.enabled = false;
  // The built-in scene's lights are set for an exposure of about 1/4 (src/scene/default_scene.cpp); automatic
  // exposure finds its own.
  if (scene.builtIn && !options.exposureGiven && !settings.autoExposure) settings.exposureEv = -2.0f;
  return settings;
}

}  // namespace salamander::app

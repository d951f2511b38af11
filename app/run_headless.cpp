#include "app/run_headless.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/report.h"
#include "app/scene_setup.h"
#include "app/window/headless_frames.h"
#include "core/log.h"
#include "output/headless_session.h"
#include "renderer/camera.h"

namespace salamander::app {

namespace {

struct Prepared {
  std::unique_ptr<LoadedScene> scene;
  std::unique_ptr<output::HeadlessSession> session;
  renderer::CameraState camera;
  renderer::RenderSettings settings;
};

Result<Prepared> prepare(gpu::GpuContext& context, const Options& options) {
  Prepared prepared;
  auto scene = loadScene(context, options);
  if (!scene) return scene.error();
  prepared.scene = std::move(scene).value();
  auto camera = initialCamera(options, *prepared.scene);
  if (!camera) return camera.error();
  prepared.camera = *camera;
  prepared.settings = initialSettings(options, *prepared.scene, context.capabilities());
  auto session = output::HeadlessSession::create(
      context, prepared.scene->gpu, prepared.scene->environment,
      {.extent = {options.width, options.height},
       .format = options.settings.gammaOutput ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB,
       .shadowResolution = options.shadowResolution});
  if (!session) return session.error();
  prepared.session = std::move(session).value();
  prepared.session->renderer().setExtraLights(options.extraLights, options.lightSeed);
  return prepared;
}

RunReport reportOf(const gpu::GpuContext& context, const Options& options, Prepared& prepared) {
  return {.context = &context,
          .options = &options,
          .scene = prepared.scene.get(),
          .frames = &prepared.session->statistics(),
          .lightCount = prepared.session->renderer().lightCount(),
          .renderTargetBytes = prepared.session->renderer().renderTargetBytes(),
          .lightingPath = prepared.settings.lighting == renderer::LightingPath::Compute ? "compute" : "fragment",
          .gbufferPath = renderer::gbufferPathName(prepared.session->renderer().gbufferPath())};
}

int finish(const gpu::GpuContext& context, const Options& options, Prepared& prepared) {
  const RunReport report = reportOf(context, options, prepared);
  std::printf("%s", formatReport(report).c_str());
  if (!options.statsPath.empty()) {
    auto status = writeReportJson(report, options.statsPath);
    if (!status) {
      log::error("{}", status.error().message);
      return 1;
    }
    std::printf("statistics written to %s\n", options.statsPath.c_str());
  }
  return 0;
}

}  // namespace

int runHeadless(gpu::GpuContext& context, const Options& options) {
  auto prepared = prepare(context, options);
  if (!prepared) {
    log::error("{}", prepared.error().message);
    return 1;
  }
  // Without --frames: 4 frames, or renderer::kTaaStillFrames (32) with TAA so that its history converges.
  const std::uint32_t defaultFrames =
      prepared->settings.antiAliasing == renderer::AntiAliasing::Taa && prepared->settings.debugView == shared::kViewFinal
          ? renderer::kTaaStillFrames
          : 4u;
  const std::uint32_t frames =
      options.supersample ? options.supersample : options.frames ? options.frames : defaultFrames;
  // --supersample: N jittered frames accumulated (cli.cpp rules out --overlay and --capture with it);
  // --overlay and --capture (app/window/headless_frames.h); plain HeadlessSession::render() otherwise.
  auto rendered = options.supersample
                      ? Result<output::ReadbackImage>(prepared->session->renderSupersampled(frames, prepared->camera,
                                                                                            prepared->settings))
                      : renderHeadlessFrames(context, *prepared->session, *prepared->scene, options, prepared->camera,
                                             prepared->settings, frames);
  if (!rendered) {
    log::error("{}", rendered.error().message);
    return 1;
  }
  const output::ReadbackImage& image = *rendered;
  const std::string path = options.outputPath.empty() ? "out/salamander.png" : options.outputPath;
  auto status = output::writePng(path, image.width, image.height, image.rgba8);
  if (!status) {
    log::error("{}", status.error().message);
    return 1;
  }
  std::printf("rendered %u frames to %s\n", frames, path.c_str());
  return finish(context, options, *prepared);
}

// runBench: app/bench.cpp.

int runIbl(gpu::GpuContext& context, const Options& options) {
  auto panorama = loadPanorama(options);
  if (!panorama) {
    log::error("{}", panorama.error().message);
    return 1;
  }
  auto environment = passes::bakeEnvironment(context, *panorama,
                                             environmentSettingsFor(options, context.capabilities().isLavapipe));
  if (!environment) {
    log::error("{}", environment.error().message);
    return 1;
  }
  auto status = passes::writeEnvironment(context, *environment, options.iblOutputDirectory);
  if (!status) {
    log::error("{}", status.error().message);
    return 1;
  }
  const passes::EnvironmentTimings& timings = environment->timings;
  std::printf("IBL maps written to %s (cube %.0f ms, irradiance %.0f ms, prefilter %.0f ms, BRDF LUT %.0f ms)\n",
              options.iblOutputDirectory.c_str(), timings.cubeMs, timings.irradianceMs, timings.prefilterMs,
              timings.brdfLutMs);
  return 0;
}

}  // namespace salamander::app

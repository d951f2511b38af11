// `salamander bench`: one configuration (scene, size, lights, lighting path) per process, headless.
// Warm-up frames render first along the same camera path and are excluded; then `--frames` frames are
// measured: per-pass GPU time from timestamps (median, p95), the GPU frame (sum of passes), the CPU
// frame (record + submit, including the wait for the frame slot: headless_session's measure) and the CPU
// thread time per frame (what the CPU spent, without waits). Table on stdout; with --stats FILE.json the
// report JSON at FILE.json and Google Benchmark JSON at FILE.benchmark.json (app/bench_report.h).
// bench/run_gpu_bench.sh runs the configurations docs/PERF.md records.
#include <algorithm>
#include <functional>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/bench_report.h"
#include "app/bench_scenes.h"
#include "app/report.h"
#include "app/run_headless.h"
#include "core/log.h"
#include "output/headless_session.h"
#include "renderer/camera.h"
#include "renderer/camera_path.h"

namespace salamander::app {

namespace {

double threadCpuMilliseconds() {
  timespec time{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &time);
  return static_cast<double>(time.tv_sec) * 1e3 + static_cast<double>(time.tv_nsec) * 1e-6;
}

std::string sceneLabel(const Options& options) {
  if (options.scenePath.empty()) return "default";
  if (options.scenePath.starts_with("stress:")) {
    auto spec = parseStressScene(options.scenePath);
    if (spec && spec->has_value()) {
      return "stress-" + std::filesystem::path((*spec)->modelPath).stem().string() + "-" +
             std::to_string((*spec)->gridSize);
    }
  }
  return std::filesystem::path(options.scenePath).stem().string();
}

std::string googleBenchmarkPath(const std::string& statsPath) {
  std::filesystem::path path(statsPath);
  return (path.parent_path() / (path.stem().string() + ".benchmark.json")).string();
}

}  // namespace

int runBench(gpu::GpuContext& context, const Options& options) {
  auto scene = loadBenchScene(context, options);
  if (!scene) {
    log::error("{}", scene.error().message);
    return 1;
  }
  auto camera = initialCamera(options, **scene);
  if (!camera) {
    log::error("{}", camera.error().message);
    return 1;
  }
  const renderer::RenderSettings settings = initialSettings(options, **scene, context.capabilities());
  auto session = output::HeadlessSession::create(
      context, (*scene)->gpu, (*scene)->environment,
      {.extent = {options.width, options.height},
       .format = options.settings.gammaOutput ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB,
       .shadowResolution = options.shadowResolution});
  if (!session) {
    log::error("{}", session.error().message);
    return 1;
  }
  output::HeadlessSession& headless = **session;
  headless.renderer().setExtraLights(options.extraLights, options.lightSeed);

  const std::uint32_t frames = options.frames ? options.frames : 200;
  const bool orbit = options.camera.empty() && (*scene)->cpu.cameras.empty();
  const renderer::CameraState base = *camera;
  // The flythrough flies along the nave with a path camera (--camera, or a scene camera named BenchCamera).
  const bool pathCamera = !options.camera.empty() ||
                          std::any_of((*scene)->cpu.cameras.begin(), (*scene)->cpu.cameras.end(),
                                      [](const scene::Camera& sceneCamera) { return sceneCamera.name == "BenchCamera"; });
  const scene::Bounds& pathBounds = (*scene)->restBounds.valid() ? (*scene)->restBounds : (*scene)->cpu.bounds;
  const bool flythrough = options.cameraPath == renderer::CameraPath::Flythrough;
  auto cameraAt = [&](std::uint32_t frame) {
    return flythrough ? renderer::flythroughCamera(base, pathBounds, pathCamera, frame)
                      : renderer::swayCamera(base, orbit, frame, frames);
  };
  const char* pathName = flythrough ? (pathCamera ? "flythrough (nave)" : "flythrough (orbit)") : orbit ? "orbit" : "sway";
  // Animated scenes play on a deterministic 60 Hz clock from --time (warm-up frames included); the CPU pose
  // evaluation counts towards the frame's CPU time.
  LoadedScene& loaded = **scene;
  std::uint32_t framesPlayed = 0;
  const std::function<void(std::uint32_t)> animate = [&](std::uint32_t) {
    loaded.setAnimationTime(options.animationTime + options.animationSpeed * (framesPlayed++) / 60.0);
  };
  const std::function<void(std::uint32_t)> beforeFrame = loaded.animator.moves() ? animate : nullptr;
  if (options.warmupFrames > 0) headless.render(options.warmupFrames, cameraAt, settings, beforeFrame);
  // Timestamps are collected when a frame slot comes round again, so the measured statistics hold the
  // last framesInFlight warm-up frames (warm already; the very last one also has the readback passes)
  // and all but the last framesInFlight measured frames.
  headless.statistics().clear();
  const double cpuStart = threadCpuMilliseconds();
  headless.render(frames, cameraAt, settings, beforeFrame);
  const double cpuThreadMsPerFrame = (threadCpuMilliseconds() - cpuStart) / static_cast<double>(frames);

  const char* lighting = settings.lighting == renderer::LightingPath::Compute ? "compute" : "fragment";
  std::printf("bench: %s, %ux%u, lighting %s, %u extra lights, %u frames after %u warm-up, camera %s\n",
              sceneLabel(options).c_str(), options.width, options.height, lighting, options.extraLights, frames,
              options.warmupFrames, pathName);
  const RunReport report{.context = &context,
                         .options = &options,
                         .scene = scene->get(),
                         .frames = &headless.statistics(),
                         .lightCount = headless.renderer().lightCount(),
                         .renderTargetBytes = headless.renderer().renderTargetBytes(),
                         .lightingPath = lighting,
                         .gbufferPath = renderer::gbufferPathName(headless.renderer().gbufferPath()),
                         .cameraPath = pathName};
  std::printf("%s", formatReport(report).c_str());
  std::printf("  CPU thread time per frame: %.3f ms\n", cpuThreadMsPerFrame);
  if (options.statsPath.empty()) return 0;

  std::error_code directoryError;  // writeReportJson() does not create folders
  const auto statsFolder = std::filesystem::path(options.statsPath).parent_path();
  if (!statsFolder.empty()) std::filesystem::create_directories(statsFolder, directoryError);
  auto status = writeReportJson(report, options.statsPath);
  if (!status) {
    log::error("{}", status.error().message);
    return 1;
  }
  std::vector<BenchEntry> entries;
  for (const auto& [name, summary] : headless.statistics().passSummaries()) {
    if (name.starts_with("readback")) continue;  // one warm-up frame's readback, not part of a frame
    entries.push_back({.pass = name, .gpuMs = summary});
  }
  entries.push_back({.pass = "frame", .gpuMs = headless.statistics().gpuFrameSummary(), .cpuMs = cpuThreadMsPerFrame});
  entries.push_back({.pass = "cpu frame", .gpuMs = headless.statistics().cpuFrameSummary()});
  const BenchConfiguration configuration{.scene = sceneLabel(options),
                                         .width = options.width,
                                         .height = options.height,
                                         .lights = options.extraLights,
                                         .lighting = lighting};
  const std::string benchmarkPath = googleBenchmarkPath(options.statsPath);
  status = writeGoogleBenchmarkJson(configuration, entries, context.capabilities().deviceName, benchmarkPath);
  if (!status) {
    log::error("{}", status.error().message);
    return 1;
  }
  std::printf("statistics written to %s and %s\n", options.statsPath.c_str(), benchmarkPath.c_str());
  return 0;
}

}  // namespace salamander::app

#include "app/window/window_app.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>

#include "app/report.h"
#include "app/run_headless.h"
#include "app/window/headless_frames.h"
#include "core/log.h"
#include "ui/key_bindings.h"
#include "ui/shader_compiler.h"

namespace salamander::app {

namespace {

constexpr std::uint64_t kDefaultCaptureFrame = 10;  // lets the swapchain and timings settle first

double secondsNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

WindowApp::WindowApp(const Options& options, output::Window& window, gpu::GpuContext& context, LoadedScene& scene,
                     ui::WindowSession& session, renderer::CameraState camera)
    : options_(options), window_(window), context_(context), scene_(scene), session_(session),
      settings_(initialSettings(options, scene, context.capabilities())), vsync_(options.vsync) {
  camera_.reset(camera, scene.restBounds.valid() ? scene.restBounds : scene.cpu.bounds);
  animation_.time = posedTime_ = scene.animationTime;
  animation_.speed = options.animationSpeed;
  animation_.duration = scene.animator.duration();
  animation_.animatedNodes = scene.animator.animatedNodeCount();
  const upload::DeformationStatistics& deformation = scene.gpu.deformation.statistics;
  animation_.joints = deformation.joints;
  animation_.skinnedInstances = deformation.skinnedInstances;
  animation_.morphedInstances = deformation.morphedInstances;
  animation_.morphTargets = deformation.morphTargets;
  for (const scene::Animation& clip : scene.cpu.animations) {
    animation_.animations.push_back({.name = clip.name, .duration = clip.duration});
  }
  for (const std::uint32_t index : scene.animator.activeAnimations()) animation_.animations[index].playing = true;
  capture_ = attachCapture(options);
  captureFrame_ = options.frames ? std::min<std::uint64_t>(options.frames, kDefaultCaptureFrame) - 1 : kDefaultCaptureFrame;
  window_.cursorPosition(lastCursorX_, lastCursorY_);
}

void WindowApp::handleKey(const output::KeyPress& press) {
  switch (ui::applyKey(press.key, press.mods, settings_)) {
    case ui::KeyAction::None: break;
    case ui::KeyAction::ToggleOverlay: overlayVisible_ = !overlayVisible_; break;
    case ui::KeyAction::ToggleVsync: vsync_ = !vsync_; break;
    case ui::KeyAction::ToggleFullscreen: window_.toggleFullscreen(); break;
    case ui::KeyAction::Screenshot: takeScreenshot(); break;
    case ui::KeyAction::ReloadShaders: reloadRequested_ = true; break;
    case ui::KeyAction::ToggleCameraMode:
      camera_.setMode(camera_.mode() == ui::CameraMode::Fly ? ui::CameraMode::Orbit : ui::CameraMode::Fly);
      break;
    case ui::KeyAction::CameraHome: camera_.home(); break;
    case ui::KeyAction::ToggleAnimation: animation_.playing = !animation_.playing; break;
    case ui::KeyAction::Quit: window_.requestClose(); break;
  }
}

ui::CameraInput WindowApp::cameraInput(double scroll) {
  const ui::Overlay* overlay = overlayVisible_ ? session_.overlay() : nullptr;
  const bool keyboardFree = overlay == nullptr || !overlay->capturesKeyboard();
  const bool mouseFree = overlay == nullptr || !overlay->capturesMouse();
  ui::CameraInput input;
  if (keyboardFree) {
    input.forward = window_.keyDown(GLFW_KEY_W);
    input.backward = window_.keyDown(GLFW_KEY_S);
    input.left = window_.keyDown(GLFW_KEY_A);
    input.right = window_.keyDown(GLFW_KEY_D);
    input.down = window_.keyDown(GLFW_KEY_Q);
    input.up = window_.keyDown(GLFW_KEY_E);
    input.fast = window_.keyDown(GLFW_KEY_LEFT_SHIFT) || window_.keyDown(GLFW_KEY_RIGHT_SHIFT);
  }
  double x = 0.0, y = 0.0;
  window_.cursorPosition(x, y);
  const bool rightButton = window_.mouseButtonDown(GLFW_MOUSE_BUTTON_RIGHT);
  // A drag that started over the scene keeps turning even when the cursor crosses the overlay.
  rotating_ = rightButton && (rotating_ || mouseFree);
  input.rotating = rotating_;
  input.cursorDelta = {static_cast<float>(x - lastCursorX_), static_cast<float>(y - lastCursorY_)};
  lastCursorX_ = x;
  lastCursorY_ = y;
  if (mouseFree) input.wheel = static_cast<float>(scroll);
  return input;
}

void WindowApp::takeScreenshot() {
  // The first unused number, so screenshots of earlier runs are kept.
  std::error_code code;
  do {
    screenshotPath_ = std::filesystem::path("out") / ("screenshot-" + std::to_string(++screenshotCount_) + ".png");
  } while (std::filesystem::exists(screenshotPath_, code));
}

void WindowApp::reloadShaders() {
  reloadRequested_ = false;
  const ui::ShaderCompiler compiler = ui::ShaderCompiler::forBuildTree();
  std::string compiled;
  if (compiler.available()) {
    const ui::ShaderCompileReport report = compiler.compileChanged();
    if (!report.ok()) {
      // The previous .spv files and the running renderer stay as they were.
      error_ = "shader compilation failed; keeping the running shaders:\n" + report.messages;
      log::error("{}", error_);
      return;
    }
    for (const std::string& name : report.compiled) compiled += (compiled.empty() ? "" : ", ") + name;
  }
  auto status = session_.reloadRenderer();
  if (!status) {
    error_ = "reload failed; keeping the running renderer: " + status.error().message;
    log::error("{}", error_);
    return;
  }
  error_.clear();
  status_ = compiler.available() ? (compiled.empty() ? "shaders reloaded (none changed)" : "recompiled and reloaded: " + compiled)
                                 : "shaders reloaded from " + gpu::shaderDirectory().string() + " (sources not found)";
  log::info("{}", status_);
}

// The clock runs while playing; a paused clock still follows the timeline slider. The scene is posed only
// when the time changed (CPU work; the GPU side is a push constant per draw, plus the visibility path's
// draw table copy).
void WindowApp::advanceAnimation(double seconds) {
  if (!scene_.animator.moves()) return;
  if (animation_.playing) animation_.time += seconds * animation_.speed;
  if (animation_.time == posedTime_) return;
  posedTime_ = animation_.time;
  scene_.setAnimationTime(animation_.time);
  // The overlay shows the last pose's CPU time; the window keeps no history of them.
  animation_.poseMilliseconds = scene_.poseMilliseconds.back();
  scene_.poseMilliseconds.clear();
}

void WindowApp::updateTitle(double now) {
  if (now - lastTitleUpdate_ < 0.5) return;
  lastTitleUpdate_ = now;
  const double frameMs = session_.history().meanCpuFrameMs(30);
  char title[160];
  std::snprintf(title, sizeof(title), "Salamander - %.1f FPS (%.2f ms) - %s - %s%s", frameMs > 0.0 ? 1000.0 / frameMs : 0.0,
                frameMs, renderer::debugViewName(settings_.debugView), renderer::tonemapperName(settings_.tonemapper),
                vsync_ ? "" : " - vsync off");
  window_.setTitle(title);
}

int WindowApp::run() {
  double previous = secondsNow();
  while (!window_.shouldClose()) {
    window_.pollEvents();
    const output::WindowEvents events = window_.takeEvents();
    const ui::Overlay* overlay = overlayVisible_ ? session_.overlay() : nullptr;
    for (const output::KeyPress& press : events.keyPresses) {
      if (overlay == nullptr || !overlay->capturesKeyboard()) handleKey(press);
    }
    if (reloadRequested_) reloadShaders();
    session_.setVsync(vsync_);

    const double now = secondsNow();
    // Frame-rate independent motion; a long stall (minimised, dragging the window) is not a huge step.
    const float seconds = static_cast<float>(std::min(now - previous, 0.25));
    previous = now;
    advanceAnimation(seconds);
    settings_.exposureFrameSeconds = seconds;  // automatic exposure adapts in real time
    ui::FrameRequest request{.camera = camera_.update(cameraInput(events.scroll), seconds),
                             .settings = &settings_,
                             .seconds = seconds};
    ui::OverlayModel model;
    if (overlayVisible_ && session_.overlay() != nullptr) {
      model = {.history = &session_.history(),
               .memory = context_.allocator().report(),
               .scene = &scene_.gpu.statistics,
               .deviceName = context_.capabilities().deviceName,
               .extent = session_.swapchain().extent(),
               .presentMode = output::presentModeName(session_.swapchain().presentMode()),
               .lightCount = session_.renderer().lightCount(),
               .settings = &settings_,
               .camera = &camera_,
               .vsync = &vsync_,
               .animation = scene_.cpu.animations.empty() ? nullptr : &animation_,
               .status = status_,
               .error = error_};
      request.overlay = &model;
    }
    request.screenshotPath = screenshotPath_;
    const bool capturing = capture_ && session_.presentedFrames() == captureFrame_;
    if (capturing) request.capture = &*capture_;

    auto outcome = session_.renderFrame(request);
    if (!outcome) {
      log::error("{}", outcome.error().message);
      return 1;
    }
    if (outcome->minimized) {
      window_.waitEvents();  // sleeps until restored (or closed): no busy loop while minimised
      continue;
    }
    if (outcome->capture) {
      reportCapture(*outcome->capture);
      capture_.reset();
    }
    if (outcome->screenshot) {
      screenshotPath_.clear();
      if (*outcome->screenshot) {
        status_ = "screenshot written to " + outcome->screenshot->value().string();
        log::info("{}", status_);
      } else {
        error_ = "screenshot failed: " + outcome->screenshot->error().message;
      }
    }
    if (model.reloadRequested) reloadRequested_ = true;
    if (model.screenshotRequested) takeScreenshot();
    updateTitle(now);
    if (options_.frames != 0 && session_.presentedFrames() >= options_.frames) window_.requestClose();
  }
  return 0;
}

int runWindow(const Options& options) {
  auto window = output::Window::create({.title = "Salamander", .size = {options.width, options.height}});
  if (!window) {
    log::warn("{}", window.error().message);
    return -1;
  }
  auto extensions = output::Window::requiredInstanceExtensions();
  if (!extensions) {
    log::warn("{}", extensions.error().message);
    return -1;
  }
  // Declared after the window: the context (and the surface inside the session) go before it.
  auto context = gpu::GpuContext::create({.validation = options.validation,
                                          .gpuName = options.gpuName,
                                          .instanceExtensions = *extensions,
                                          .presentation = true});
  if (!context) {
    log::error("{}", context.error().message);
    if (stats::RenderDocCapture::loaded()) log::error("{}", stats::RenderDocCapture::unsupportedDeviceHint());
    return 1;
  }
  int result = 0;
  {
    auto scene = loadScene(**context, options);
    if (!scene) {
      log::error("{}", scene.error().message);
      return 1;
    }
    auto camera = initialCamera(options, **scene);
    if (!camera) {
      log::error("{}", camera.error().message);
      return 1;
    }
    auto session = ui::WindowSession::create(**context, **window, (*scene)->gpu, (*scene)->environment,
                                             {.shadowResolution = options.shadowResolution,
                                              .vsync = options.vsync,
                                              .overlay = true,
                                              .gammaOutput = options.settings.gammaOutput});
    if (!session) {
      log::error("{}", session.error().message);
      return 1;
    }
    (*session)->setExtraLights(options.extraLights, options.lightSeed);
    WindowApp app(options, **window, **context, **scene, **session, *camera);
    result = app.run();
    if (!options.statsPath.empty()) {
      const RunReport report{.context = context->get(),
                             .options = &options,
                             .scene = scene->get(),
                             .frames = &(*session)->statistics(),
                             .lightCount = (*session)->renderer().lightCount(),
                             .renderTargetBytes = (*session)->renderer().renderTargetBytes()};
      if (auto written = writeReportJson(report, options.statsPath); !written) log::error("{}", written.error().message);
    }
  }
  const auto& validation = (*context)->validation();
  if (options.validation && (validation.errors > 0 || validation.warnings > 0)) {
    log::error("validation reported {} errors and {} warnings", validation.errors.load(), validation.warnings.load());
    if (result == 0) result = 3;
  }
  return result;
}

}  // namespace salamander::app

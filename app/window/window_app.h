// Window mode: the interactive application. Input (keys, mouse) -> camera rig, settings and requests ->
// ui::WindowSession (which renders, presents and deals with the swapchain). Keys:
//   WASD/QE + right mouse + wheel + Shift  fly camera (C: orbit around the scene, H: home)
//   1..9, 0, Tab/Shift+Tab                 debug views        T/Shift+T  tone mapper
//   F1 or `                                overlay            V          vsync
//   F11 fullscreen   F12 screenshot (out/screenshot-N.png)   R reload shaders   Space play/pause   Esc quit
// Animations (issue 14) advance with the frame clock x --animation-speed from --time; the overlay's
// Animation panel pauses, scrubs and changes the speed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "app/options.h"
#include "app/scene_setup.h"
#include "output/window.h"
#include "stats/capture.h"
#include "ui/camera_controller.h"
#include "ui/window_session.h"

namespace salamander::app {

class WindowApp {
 public:
  WindowApp(const Options& options, output::Window& window, gpu::GpuContext& context, LoadedScene& scene,
            ui::WindowSession& session, renderer::CameraState camera);
  // Runs until the window closes (or --frames frames were presented). Returns the exit code.
  int run();

 private:
  void handleKey(const output::KeyPress& press);
  ui::CameraInput cameraInput(double scroll);
  void reloadShaders();
  void takeScreenshot();
  void updateTitle(double now);
  void advanceAnimation(double seconds);

  const Options& options_;
  output::Window& window_;
  gpu::GpuContext& context_;
  LoadedScene& scene_;
  ui::WindowSession& session_;
  ui::CameraRig camera_;
  renderer::RenderSettings settings_;
  bool overlayVisible_ = true;
  bool vsync_ = true;
  bool reloadRequested_ = false;
  std::filesystem::path screenshotPath_;  // pending screenshot
  std::uint32_t screenshotCount_ = 0;
  std::optional<stats::RenderDocCapture> capture_;
  std::uint64_t captureFrame_ = 0;  // presented-frame index to capture
  std::string status_;
  std::string error_;
  double lastCursorX_ = 0.0, lastCursorY_ = 0.0;
  bool rotating_ = false;
  double lastTitleUpdate_ = 0.0;
  ui::AnimationControls animation_;
  double posedTime_ = 0.0;  // the time scene_ is posed at
};

// Creates the window, the device (with presentation), loads the scene and runs the app. Returns -1 only
// when no window can be created (the caller falls back to headless).
int runWindow(const Options& options);

}  // namespace salamander::app

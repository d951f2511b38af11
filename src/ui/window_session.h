// The interactive frame loop's GPU side: frames in flight, the swapchain, the renderer, the overlay and
// per-pass timing for one window. The application (app/window/) turns input into a FrameRequest per
// frame; renderFrame() acquires, declares the renderer's passes and the overlay into a frame graph,
// submits, presents, and deals with everything a window can do to a swapchain:
//   - out of date / suboptimal (acquire or present) and a changed framebuffer size: the swapchain is
//     recreated (the renderer's targets resized to match) and the frame is skipped if nothing was acquired;
//   - a minimised window (iconified, or a 0x0 framebuffer): nothing is rendered and the outcome says so;
//     the caller waits for events instead of spinning.
// Screenshots (F12) copy the presented image in the same graph and are written once the frame is done.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/result.h"
#include "frame/frame_ring.h"
#include "gpu/timestamps.h"
#include "output/swapchain.h"
#include "output/window.h"
#include "renderer/renderer.h"
#include "stats/capture.h"
#include "stats/frame_statistics.h"
#include "ui/frame_history.h"
#include "ui/overlay.h"

namespace salamander::ui {

struct WindowSessionOptions {
  std::uint32_t framesInFlight = 2;
  std::uint32_t shadowResolution = 2048;
  bool vsync = true;
  bool overlay = true;       // create the overlay (whether a frame draws it is per request)
  bool gammaOutput = false;  // prefer UNORM swapchain formats (the renderer encodes gamma itself)
};

struct FrameRequest {
  renderer::CameraState camera;
  // Read after the overlay's widgets ran, so that edits made in the overlay apply to this frame.
  const renderer::RenderSettings* settings = nullptr;
  OverlayModel* overlay = nullptr;        // null: no overlay in this frame
  float seconds = 0.0f;                   // since the previous frame (ImGui's clock)
  std::filesystem::path screenshotPath;  // non-empty: write the presented image here as PNG
  stats::RenderDocCapture* capture = nullptr;  // non-null: capture this frame
};

struct FrameOutcome {
  bool presented = false;
  bool minimized = false;  // nothing to render into: wait for events before the next frame
  // Set when the request asked for a screenshot and this frame was presented.
  std::optional<Result<std::filesystem::path>> screenshot;
  std::optional<Result<std::filesystem::path>> capture;
};

class WindowSession {
 public:
  // `window`, `scene` and `environment` must outlive the session.
  static Result<std::unique_ptr<WindowSession>> create(gpu::GpuContext& context, output::Window& window,
                                                       const upload::GpuScene& scene,
                                                       const passes::Environment& environment,
                                                       const WindowSessionOptions& options);
  ~WindowSession();  // waits for the GPU

  // Renders and presents one frame (see the file comment). Fails only on unrecoverable errors.
  Result<FrameOutcome> renderFrame(const FrameRequest& request);

  // Recreates the renderer, which loads every pipeline's SPIR-V again (after shaders were recompiled).
  // On failure the previous renderer stays in use and the error is returned.
  Status reloadRenderer();
  void setVsync(bool vsync);
  void setExtraLights(std::uint32_t count, std::uint32_t seed);

  [[nodiscard]] renderer::Renderer& renderer() { return *renderer_; }
  [[nodiscard]] const output::Swapchain& swapchain() const { return *swapchain_; }
  [[nodiscard]] const FrameHistory& history() const { return history_; }
  [[nodiscard]] stats::FrameStatistics& statistics() { return statistics_; }
  [[nodiscard]] std::uint64_t presentedFrames() const { return presentedFrames_; }
  [[nodiscard]] std::uint32_t swapchainRecreations() const { return recreations_; }
  [[nodiscard]] Overlay* overlay() { return overlay_.get(); }

 private:
  WindowSession(gpu::GpuContext& context, output::Window& window, const upload::GpuScene& scene,
                const passes::Environment& environment, const WindowSessionOptions& options)
      : context_(context), window_(window), scene_(scene), environment_(environment), options_(options),
        ring_(context, options.framesInFlight), timer_(context, options.framesInFlight) {}
  Status initialize();
  // Recreates the swapchain for the window's size; returns false while minimised.
  Result<bool> recreateSwapchain();
  Result<std::unique_ptr<renderer::Renderer>> makeRenderer() const;
  Status remakeOverlay();
  void addScreenshotCopy(frame::RenderGraph& graph, const passes::TargetImage& output);
  Result<std::filesystem::path> writeScreenshot(const std::filesystem::path& path) const;

  gpu::GpuContext& context_;
  output::Window& window_;
  const upload::GpuScene& scene_;
  const passes::Environment& environment_;
  WindowSessionOptions options_;
  frame::FrameRing ring_;
  gpu::GpuTimer timer_;
  std::unique_ptr<output::Swapchain> swapchain_;
  std::unique_ptr<renderer::Renderer> renderer_;
  std::unique_ptr<Overlay> overlay_;
  bool needsRecreate_ = false;
  std::uint32_t recreations_ = 0;
  std::uint64_t presentedFrames_ = 0;
  std::uint32_t extraLights_ = 0;
  std::uint32_t lightSeed_ = 1;
  FrameHistory history_;
  stats::FrameStatistics statistics_;
  std::optional<std::chrono::steady_clock::time_point> lastFrameStart_;
  gpu::Buffer screenshotBuffer_;  // valid from a screenshot frame's recording until it is written
};

}  // namespace salamander::ui

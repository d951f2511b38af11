// `--headless --overlay`: the headless loop of output::HeadlessSession with the overlay pass added
// between tonemap and the readback, so the written PNG shows what the window would. The overlay has no
// input here; it shows the statistics of the frames rendered so far and the settings in effect.
#pragma once

#include <functional>
#include <memory>

#include "core/result.h"
#include "frame/frame_ring.h"
#include "gpu/timestamps.h"
#include "output/offscreen_target.h"
#include "renderer/renderer.h"
#include "stats/capture.h"
#include "stats/frame_statistics.h"
#include "ui/frame_history.h"
#include "ui/overlay.h"

namespace salamander::ui {

struct HeadlessOverlayOptions {
  VkExtent2D extent{1280, 720};
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  std::uint32_t shadowResolution = 2048;
  std::uint32_t extraLights = 0;
  std::uint32_t lightSeed = 1;
};

class HeadlessOverlaySession {
 public:
  // `scene` and `environment` must outlive the session.
  static Result<std::unique_ptr<HeadlessOverlaySession>> create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                                const passes::Environment& environment,
                                                                const HeadlessOverlayOptions& options);
  ~HeadlessOverlaySession();

  // Renders `frames` frames with the overlay and reads back the last. Timings go into `statistics`.
  // With `capture`, the last frame is captured through RenderDoc; the outcome is stored in captureResult().
  output::ReadbackImage render(std::uint32_t frames, const renderer::CameraState& camera,
                               const renderer::RenderSettings& settings, stats::FrameStatistics& statistics,
                               stats::RenderDocCapture* capture = nullptr);
  [[nodiscard]] const std::optional<Result<std::filesystem::path>>& captureResult() const { return captureResult_; }
  [[nodiscard]] renderer::Renderer& renderer() { return *renderer_; }

 private:
  HeadlessOverlaySession(gpu::GpuContext& context, const upload::GpuScene& scene)
      : context_(context), scene_(scene), ring_(context, 2), timer_(context, 2) {}

  gpu::GpuContext& context_;
  const upload::GpuScene& scene_;
  HeadlessOverlayOptions options_;
  frame::FrameRing ring_;
  gpu::GpuTimer timer_;
  output::OffscreenTarget target_;
  std::unique_ptr<renderer::Renderer> renderer_;
  std::unique_ptr<Overlay> overlay_;
  FrameHistory history_;
  std::optional<Result<std::filesystem::path>> captureResult_;
};

}  // namespace salamander::ui

// Headless rendering: frames in flight, the renderer, an offscreen target and per-pass GPU timing, with no
// surface. render() draws frames and returns the last one's pixels. The path `--headless`, the tests
// and the benchmark share.
#pragma once

#include <functional>
#include <memory>

#include "core/result.h"
#include "frame/frame_ring.h"
#include "gpu/timestamps.h"
#include "output/offscreen_target.h"
#include "renderer/renderer.h"
#include "stats/frame_statistics.h"

namespace salamander::output {

struct HeadlessOptions {
  VkExtent2D extent{1280, 720};
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  std::uint32_t framesInFlight = 2;
  std::uint32_t shadowResolution = 2048;
};

class HeadlessSession {
 public:
  static Result<std::unique_ptr<HeadlessSession>> create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                         const passes::Environment& environment,
                                                         const HeadlessOptions& options);
  ~HeadlessSession();

  // Renders `frames` frames (camera may move per frame through `cameraAt`), reads back the last one.
  // Statistics of every frame go into statistics(). `beforeFrame(frame)`, when given, runs once per frame
  // before the frame is built (after its slot's previous frame completed): to pose an animation.
  ReadbackImage render(std::uint32_t frames, const std::function<renderer::CameraState(std::uint32_t)>& cameraAt,
                       const renderer::RenderSettings& settings,
                       const std::function<void(std::uint32_t)>& beforeFrame = nullptr);
  // As above with the settings chosen per frame.
  ReadbackImage render(std::uint32_t frames, const std::function<renderer::CameraState(std::uint32_t)>& cameraAt,
                       const std::function<renderer::RenderSettings(std::uint32_t)>& settingsAt,
                       const std::function<void(std::uint32_t)>& beforeFrame = nullptr);
  ReadbackImage render(std::uint32_t frames, const renderer::CameraState& camera, const renderer::RenderSettings& settings) {
    return render(frames, [&](std::uint32_t) { return camera; }, settings);
  }
  // Supersampling (`--supersample`): `samples` frames of the still view, frame k jittered by
  // renderer::haltonJitter(k) and accumulated (RenderSettings::accumulationFrame = k); the last frame's
  // pixels are the `samples`-sample image, box-filtered over each pixel.
  ReadbackImage renderSupersampled(std::uint32_t samples, const renderer::CameraState& camera,
                                   const renderer::RenderSettings& settings);
  // Recreates targets at a new size (waits for the GPU).
  Status resize(VkExtent2D extent);

  renderer::Renderer& renderer() { return *renderer_; }
  stats::FrameStatistics& statistics() { return statistics_; }
  [[nodiscard]] VkExtent2D extent() const { return target_.extent(); }

 private:
  HeadlessSession(gpu::GpuContext& context) : context_(context), ring_(context, 2), timer_(context, 2) {}

  gpu::GpuContext& context_;
  HeadlessOptions options_;
  frame::FrameRing ring_;
  gpu::GpuTimer timer_;
  OffscreenTarget target_;
  std::unique_ptr<renderer::Renderer> renderer_;
  stats::FrameStatistics statistics_;
};

}  // namespace salamander::output

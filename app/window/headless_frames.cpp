#include "app/window/headless_frames.h"

#include <cstdio>

#include "core/log.h"
#include "ui/headless_overlay.h"

namespace salamander::app {

std::optional<stats::RenderDocCapture> attachCapture(const Options& options) {
  if (options.capturePath.empty()) return std::nullopt;
  auto capture = stats::RenderDocCapture::attach(options.capturePath);
  if (!capture) {
    std::printf("--capture %s: %s; continuing without a capture\n", options.capturePath.c_str(),
                capture.error().message.c_str());
    return std::nullopt;
  }
  std::printf("RenderDoc in-app API %s attached; one frame will be captured to %s\n", capture->apiVersion().c_str(),
              options.capturePath.c_str());
  return std::move(capture).value();
}

void reportCapture(const Result<std::filesystem::path>& result) {
  if (result) {
    std::printf("RenderDoc capture written to %s\n", result->string().c_str());
  } else {
    log::error("RenderDoc capture failed: {}", result.error().message);
  }
}

Result<output::ReadbackImage> renderHeadlessFrames(gpu::GpuContext& context, output::HeadlessSession& session,
                                                   const LoadedScene& scene, const Options& options,
                                                   const renderer::CameraState& camera,
                                                   const renderer::RenderSettings& settings, std::uint32_t frames) {
  std::optional<stats::RenderDocCapture> capture = attachCapture(options);
  if (options.overlay) {
    auto overlaySession = ui::HeadlessOverlaySession::create(
        context, scene.gpu, scene.environment,
        {.extent = session.extent(),
         .format = options.settings.gammaOutput ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB,
         .shadowResolution = options.shadowResolution,
         .extraLights = options.extraLights,
         .lightSeed = options.lightSeed});
    if (!overlaySession) return overlaySession.error();
    output::ReadbackImage image =
        (*overlaySession)->render(frames, camera, settings, session.statistics(), capture ? &*capture : nullptr);
    if ((*overlaySession)->captureResult()) reportCapture(*(*overlaySession)->captureResult());
    return image;
  }
  if (!capture) return session.render(frames, camera, settings);
  // The capture holds exactly the last frame: everything before it runs outside the capture.
  if (frames > 1) session.render(frames - 1, camera, settings);
  capture->begin(context.instance());
  output::ReadbackImage image = session.render(1, camera, settings);
  reportCapture(capture->end(context.instance()));
  return image;
}

}  // namespace salamander::app

#include "ui/headless_overlay.h"

#include <chrono>

namespace salamander::ui {

Result<std::unique_ptr<HeadlessOverlaySession>> HeadlessOverlaySession::create(gpu::GpuContext& context,
                                                                               const upload::GpuScene& scene,
                                                                               const passes::Environment& environment,
                                                                               const HeadlessOverlayOptions& options) {
  std::unique_ptr<HeadlessOverlaySession> session(new HeadlessOverlaySession(context, scene));
  session->options_ = options;
  auto target = output::OffscreenTarget::create(context, options.extent, options.format);
  if (!target) return target.error();
  session->target_ = std::move(target).value();
  auto created = renderer::Renderer::create(context, scene, environment,
                                            {.extent = options.extent,
                                             .outputFormat = options.format,
                                             .framesInFlight = 2,
                                             .shadowResolution = options.shadowResolution});
  if (!created) return created.error();
  session->renderer_ = std::move(created).value();
  session->renderer_->setExtraLights(options.extraLights, options.lightSeed);
  auto overlay = Overlay::create(context, {.outputFormat = options.format, .framesInFlight = 2, .window = nullptr});
  if (!overlay) return overlay.error();
  session->overlay_ = std::move(overlay).value();
  return session;
}

HeadlessOverlaySession::~HeadlessOverlaySession() {
  ring_.waitAll();
  overlay_.reset();
}

output::ReadbackImage HeadlessOverlaySession::render(std::uint32_t frames, const renderer::CameraState& camera,
                                                     const renderer::RenderSettings& settings,
                                                     stats::FrameStatistics& statistics, stats::RenderDocCapture* capture) {
  renderer::RenderSettings shown = settings;  // the overlay's widgets may write; headless has no input
  std::optional<std::chrono::steady_clock::time_point> previous;
  for (std::uint32_t index = 0; index < frames; ++index) {
    const bool last = index + 1 == frames;
    const auto start = std::chrono::steady_clock::now();
    if (previous) history_.addCpuFrame(std::chrono::duration<double, std::milli>(start - *previous).count());
    const float seconds = previous ? std::chrono::duration<float>(start - *previous).count() : 1.0f / 60.0f;
    previous = start;
    if (last && capture) capture->begin(context_.instance());

    frame::FrameRing::Frame frame = ring_.begin();
    timer_.beginFrame(frame.commandBuffer, frame.slot);
    if (frame.index >= ring_.framesInFlight() && !timer_.lastResults().empty()) {
      statistics.addGpuFrame(timer_.lastResults());
      history_.addGpuFrame(timer_.lastResults());
    }
    frame::RenderGraph graph;
    graph.setLabelFunctions(context_.beginLabelFunction(), context_.endLabelFunction());
    const passes::TargetImage output = target_.import(graph);
    OverlayModel model{.history = &history_,
                       .memory = context_.allocator().report(),
                       .scene = &scene_.statistics,
                       .deviceName = context_.capabilities().deviceName,
                       .extent = target_.extent(),
                       .lightCount = renderer_->lightCount(),
                       .settings = &shown};
    overlay_->newFrame(target_.extent(), seconds);
    overlay_->build(model);
    renderer_->buildFrame(graph, output, camera, settings, frame.slot);
    overlay_->addTo(graph, output, target_.extent());
    target_.addReadback(graph, last);
    graph.compile();
    graph.execute(frame.commandBuffer, &timer_);
    renderer_->finishFrame(graph);
    target_.finishFrame(graph);
    ring_.submit(frame, {}, {});
    if (last && capture) captureResult_ = capture->end(context_.instance());
    statistics.addCpuFrameMs(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  ring_.waitAll();
  return target_.read();
}

}  // namespace salamander::ui

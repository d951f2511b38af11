#include "output/headless_session.h"

#include <chrono>

namespace salamander::output {

namespace {
// Creating targets fails only when GPU memory is exhausted; the report says where the memory went.
Error withMemoryReport(const gpu::GpuContext& context, const Error& error) {
  return makeError("{}\nGPU memory when it failed:\n{}", error.message, context.allocator().report().format());
}
}  // namespace

Result<std::unique_ptr<HeadlessSession>> HeadlessSession::create(gpu::GpuContext& context, const upload::GpuScene& scene,
                                                                 const passes::Environment& environment,
                                                                 const HeadlessOptions& options) {
  std::unique_ptr<HeadlessSession> session(new HeadlessSession(context));
  session->options_ = options;
  auto target = OffscreenTarget::create(context, options.extent, options.format);
  if (!target) return withMemoryReport(context, target.error());
  session->target_ = std::move(target).value();
  auto renderer = renderer::Renderer::create(context, scene, environment,
                                             {.extent = options.extent,
                                              .outputFormat = options.format,
                                              .framesInFlight = 2,
                                              .shadowResolution = options.shadowResolution});
  if (!renderer) return withMemoryReport(context, renderer.error());
  session->renderer_ = std::move(renderer).value();
  return session;
}

HeadlessSession::~HeadlessSession() { ring_.waitAll(); }

ReadbackImage HeadlessSession::render(std::uint32_t frames,
                                      const std::function<renderer::CameraState(std::uint32_t)>& cameraAt,
                                      const renderer::RenderSettings& settings,
                                      const std::function<void(std::uint32_t)>& beforeFrame) {
  return render(frames, cameraAt, [&](std::uint32_t) { return settings; }, beforeFrame);
}

ReadbackImage HeadlessSession::renderSupersampled(std::uint32_t samples, const renderer::CameraState& camera,
                                                  const renderer::RenderSettings& settings) {
  return render(
      samples, [&](std::uint32_t) { return camera; },
      [&](std::uint32_t index) {
        renderer::RenderSettings jittered = settings;
        jittered.jitterPixels = renderer::haltonJitter(index);
        jittered.accumulationFrame = static_cast<std::int32_t>(index);
        return jittered;
      });
}

ReadbackImage HeadlessSession::render(std::uint32_t frames,
                                      const std::function<renderer::CameraState(std::uint32_t)>& cameraAt,
                                      const std::function<renderer::RenderSettings(std::uint32_t)>& settingsAt,
                                      const std::function<void(std::uint32_t)>& beforeFrame) {
  for (std::uint32_t index = 0; index < frames; ++index) {
    const auto start = std::chrono::steady_clock::now();
    frame::FrameRing::Frame frame = ring_.begin();
    // The slot's previous frame has completed: its timestamps are ready.
    timer_.beginFrame(frame.commandBuffer, frame.slot);
    if (frame.index >= ring_.framesInFlight()) statistics_.addGpuFrame(timer_.lastResults());
    if (beforeFrame) beforeFrame(index);

    frame::RenderGraph graph;
    graph.setLabelFunctions(context_.beginLabelFunction(), context_.endLabelFunction());
    const passes::TargetImage output = target_.import(graph);
    const renderer::RenderSettings settings = settingsAt(index);
    renderer_->buildFrame(graph, output, cameraAt(index), settings, frame.slot);
    target_.addReadback(graph, index + 1 == frames);
    graph.compile();
    graph.execute(frame.commandBuffer, &timer_);
    renderer_->finishFrame(graph);
    target_.finishFrame(graph);
    ring_.submit(frame, {}, {});
    statistics_.addCpuFrameMs(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  ring_.waitAll();
  return target_.read();
}

Status HeadlessSession::resize(VkExtent2D extent) {
  ring_.waitAll();
  // Nothing is in flight: what earlier resizes replaced is released now, so that a storm of resizes with no
  // frame in between does not pile up old targets.
  context_.collectGarbage();
  auto target = OffscreenTarget::create(context_, extent, options_.format);
  if (!target) return withMemoryReport(context_, target.error());
  // The renderer's targets first: when they do not fit, the session keeps its old size, consistent.
  if (auto resized = renderer_->resize(extent); !resized) return withMemoryReport(context_, resized.error());
  target_ = std::move(target).value();
  return success();
}

}  // namespace salamander::output

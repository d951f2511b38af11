#include "ui/window_session.h"

#include <cstring>

#include "core/check.h"
#include "core/log.h"
#include "output/image_file.h"

namespace salamander::ui {

namespace {

bool sameExtent(VkExtent2D a, VkExtent2D b) { return a.width == b.width && a.height == b.height; }

}  // namespace

Result<std::unique_ptr<WindowSession>> WindowSession::create(gpu::GpuContext& context, output::Window& window,
                                                             const upload::GpuScene& scene,
                                                             const passes::Environment& environment,
                                                             const WindowSessionOptions& options) {
  std::unique_ptr<WindowSession> session(new WindowSession(context, window, scene, environment, options));
  SALAMANDER_TRY(session->initialize());
  return session;
}

Status WindowSession::initialize() {
  auto surface = window_.createSurface(context_.instance());
  if (!surface) return surface.error();
  output::SwapchainOptions swapchainOptions{.vsync = options_.vsync, .framesInFlight = options_.framesInFlight};
  if (options_.gammaOutput) swapchainOptions.preferredFormats = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM};
  auto swapchain = output::Swapchain::create(context_, *surface, window_.framebufferExtent(), swapchainOptions);
  if (!swapchain) return swapchain.error();
  swapchain_ = std::move(swapchain).value();
  if (!swapchain_->valid()) return makeError("the window has no area to render into");
  auto created = makeRenderer();
  if (!created) return created.error();
  renderer_ = std::move(created).value();
  if (options_.overlay) SALAMANDER_TRY(remakeOverlay());
  return success();
}

WindowSession::~WindowSession() {
  ring_.waitAll();
  overlay_.reset();
}

Result<std::unique_ptr<renderer::Renderer>> WindowSession::makeRenderer() const {
  auto created = renderer::Renderer::create(context_, scene_, environment_,
                                            {.extent = swapchain_->extent(),
                                             .outputFormat = swapchain_->format(),
                                             .framesInFlight = options_.framesInFlight,
                                             .shadowResolution = options_.shadowResolution});
  if (!created) return created.error();
  created.value()->setExtraLights(extraLights_, lightSeed_);
  return std::move(created).value();
}

Status WindowSession::remakeOverlay() {
  overlay_.reset();  // one ImGui context at a time
  auto overlay = Overlay::create(context_, {.outputFormat = swapchain_->format(),
                                            .framesInFlight = options_.framesInFlight,
                                            .window = window_.handle()});
  if (!overlay) return overlay.error();
  overlay_ = std::move(overlay).value();
  return success();
}

void WindowSession::setExtraLights(std::uint32_t count, std::uint32_t seed) {
  extraLights_ = count;
  lightSeed_ = seed;
  renderer_->setExtraLights(count, seed);
}

void WindowSession::setVsync(bool vsync) {
  if (swapchain_->vsync() == vsync) return;
  // The present mode is fixed at swapchain creation.
  swapchain_->setVsync(vsync);
  needsRecreate_ = true;
}

Status WindowSession::reloadRenderer() {
  ring_.waitAll();
  auto created = makeRenderer();
  if (!created) return created.error();
  renderer_ = std::move(created).value();  // the old one's objects are destroyed once unused
  return success();
}

Result<bool> WindowSession::recreateSwapchain() {
  ring_.waitAll();
  // The views the overlay's framebuffers name are destroyed by the recreation.
  if (overlay_) overlay_->releaseFramebuffers();
  const VkFormat previousFormat = swapchain_->format();
  auto recreated = swapchain_->recreate(window_.framebufferExtent());
  if (!recreated) return recreated.error();
  if (!*recreated) return false;
  needsRecreate_ = false;
  ++recreations_;
  if (swapchain_->format() != previousFormat) {
    // Pipelines writing the output are built for its format.
    auto created = makeRenderer();
    if (!created) return created.error();
    renderer_ = std::move(created).value();
    if (overlay_) SALAMANDER_TRY(remakeOverlay());
  } else if (!sameExtent(renderer_->extent(), swapchain_->extent())) {
    SALAMANDER_TRY(renderer_->resize(swapchain_->extent()));
  }
  return true;
}

Result<FrameOutcome> WindowSession::renderFrame(const FrameRequest& request) {
  SALAMANDER_CHECK(request.settings != nullptr, "FrameRequest::settings is required");
  FrameOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  if (lastFrameStart_) {
    const double milliseconds = std::chrono::duration<double, std::milli>(start - *lastFrameStart_).count();
    history_.addCpuFrame(milliseconds);
    statistics_.addCpuFrameMs(milliseconds);
  }
  lastFrameStart_ = start;

  const VkExtent2D framebuffer = window_.framebufferExtent();
  // Iconified counts too: some platforms keep the size of an iconified window, and a FIFO present to
  // an unmapped X11 window may never complete.
  if (window_.minimized()) {
    outcome.minimized = true;
    lastFrameStart_.reset();  // the time spent minimised is not a frame
    return outcome;
  }
  if (needsRecreate_ || !swapchain_->valid() || !sameExtent(framebuffer, swapchain_->extent())) {
    auto recreated = recreateSwapchain();
    if (!recreated) return recreated.error();
    if (!*recreated) {
      outcome.minimized = true;
      lastFrameStart_.reset();
      return outcome;
    }
  }

  if (request.capture) request.capture->begin(context_.instance());
  frame::FrameRing::Frame frame = ring_.begin();
  std::optional<output::AcquiredImage> acquired = swapchain_->acquire(frame.slot);
  if (!acquired) {
    // Out of date: nothing was signalled. The begun command buffer is submitted empty so that the ring's
    // bookkeeping stays simple; the next frame recreates the swapchain.
    ring_.submit(frame, {}, {});
    needsRecreate_ = true;
    if (request.capture) outcome.capture = request.capture->end(context_.instance());
    return outcome;
  }
  // The slot's previous frame has completed: its timestamps are ready.
  timer_.beginFrame(frame.commandBuffer, frame.slot);
  if (frame.index >= ring_.framesInFlight() && !timer_.lastResults().empty()) {
    history_.addGpuFrame(timer_.lastResults());
    statistics_.addGpuFrame(timer_.lastResults());
  }

  frame::RenderGraph graph;
  graph.setLabelFunctions(context_.beginLabelFunction(), context_.endLabelFunction());
  const passes::TargetImage output = swapchain_->import(graph, *acquired);
  const bool drawOverlay = overlay_ && request.overlay;
  if (drawOverlay) {
    // Widgets first: edits made through them apply to this frame's settings.
    overlay_->newFrame(swapchain_->extent(), request.seconds);
    overlay_->build(*request.overlay);
  }
  renderer_->buildFrame(graph, output, request.camera, *request.settings, frame.slot);
  if (drawOverlay) overlay_->addTo(graph, output, swapchain_->extent());
  const bool screenshot = !request.screenshotPath.empty() && swapchain_->readable();
  if (screenshot) addScreenshotCopy(graph, output);
  graph.compile();
  graph.execute(frame.commandBuffer, &timer_);
  renderer_->finishFrame(graph);
  ring_.submit(frame, {swapchain_->acquireWait(*acquired)}, {swapchain_->presentSignal(*acquired)});
  if (swapchain_->present(*acquired) == output::PresentResult::NeedsRecreate) needsRecreate_ = true;
  if (request.capture) outcome.capture = request.capture->end(context_.instance());
  outcome.presented = true;
  ++presentedFrames_;

  if (!request.screenshotPath.empty()) {
    outcome.screenshot = screenshot ? writeScreenshot(request.screenshotPath)
                                    : Result<std::filesystem::path>(makeError("this swapchain's images cannot be read back"));
  }
  return outcome;
}

void WindowSession::addScreenshotCopy(frame::RenderGraph& graph, const passes::TargetImage& output) {
  const VkExtent2D extent = swapchain_->extent();
  auto buffer = gpu::Buffer::create(context_, {.size = VkDeviceSize{extent.width} * extent.height * 4,
                                               .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               .memory = gpu::MemoryUsage::Readback,
                                               .category = gpu::MemoryCategory::Staging,
                                               .name = "screenshot readback"});
  SALAMANDER_CHECK(buffer.ok(), "cannot allocate the screenshot readback buffer");
  screenshotBuffer_ = std::move(buffer).value();
  const frame::BufferHandle handle =
      graph.importBuffer({.name = "screenshot readback", .buffer = screenshotBuffer_.handle(), .size = screenshotBuffer_.size()});
  const VkBuffer destination = screenshotBuffer_.handle();
  const VkImage image = output.image;
  graph.addPass("screenshot", {{output.handle, frame::Use::TransferSource}}, {{handle, frame::Use::TransferDestination}},
                [image, destination, extent](VkCommandBuffer commandBuffer) {
                  const VkBufferImageCopy region{
                      .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
                      .imageExtent = {extent.width, extent.height, 1},
                  };
                  vkCmdCopyImageToBuffer(commandBuffer, image, frame::accessState(frame::Use::TransferSource).layout,
                                         destination, 1, &region);
                });
  // Makes the copy visible to the host once the frame's submission has completed.
  graph.finalUse(handle, frame::Use::HostRead);
}

Result<std::filesystem::path> WindowSession::writeScreenshot(const std::filesystem::path& path) const {
  ring_.waitAll();
  screenshotBuffer_.invalidate();
  const VkExtent2D extent = swapchain_->extent();
  const std::size_t pixels = static_cast<std::size_t>(extent.width) * extent.height;
  std::vector<std::uint8_t> rgba(screenshotBuffer_.mapped(), screenshotBuffer_.mapped() + pixels * 4);
  const VkFormat format = swapchain_->format();
  const bool bgra = format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM;
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    if (bgra) std::swap(rgba[pixel * 4], rgba[pixel * 4 + 2]);
    rgba[pixel * 4 + 3] = 255;  // the window is opaque whatever alpha the passes left
  }
  SALAMANDER_TRY(output::writePng(path, extent.width, extent.height, rgba));
  return path;
}

}  // namespace salamander::ui

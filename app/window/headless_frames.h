// The headless run's frames with the window mode's extras: `--overlay` (the overlay drawn into the
// output) and `--capture FILE.rdc` (a RenderDoc capture of the last frame). Without either it is
// exactly HeadlessSession::render().
#pragma once

#include <optional>

#include "app/options.h"
#include "app/scene_setup.h"
#include "output/headless_session.h"
#include "stats/capture.h"

namespace salamander::app {

// --capture: attaches to RenderDoc if the process runs under it. Prints what happens either way; nullopt
// when no capture will be taken (not requested, or not under RenderDoc: the run continues).
std::optional<stats::RenderDocCapture> attachCapture(const Options& options);
// Prints where the capture went (or why it failed).
void reportCapture(const Result<std::filesystem::path>& result);

// Renders `frames` frames and returns the last one's pixels. Statistics go into session.statistics().
Result<output::ReadbackImage> renderHeadlessFrames(gpu::GpuContext& context, output::HeadlessSession& session,
                                                   const LoadedScene& scene, const Options& options,
                                                   const renderer::CameraState& camera,
                                                   const renderer::RenderSettings& settings, std::uint32_t frames);

}  // namespace salamander::app

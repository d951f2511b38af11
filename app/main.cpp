// Salamander's entry point: CLI -> load -> upload -> frame loop -> present (window) or readback (headless).
#include <cstdlib>

#include "app/options.h"
#include "app/run_headless.h"
#include "core/log.h"
#include "gpu/context.h"
#include "stats/capture.h"

int main(int argc, char** argv) {
  using namespace salamander;
  int exitCode = 0;
  auto options = app::parseOptions(argc, argv, exitCode);
  if (!options) return exitCode;

  const bool hasDisplay = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
  if (options->command == app::Command::Render && !options->headless && hasDisplay) {
    const int result = app::runWindow(*options);
    if (result >= 0) return result;
    log::warn("no window could be opened; rendering headless instead");
  }

  auto context = gpu::GpuContext::create({.validation = options->validation,
                                          .gpuName = options->gpuName,
                                          .memoryCapBytes = options->memoryCapMegabytes << 20});
  if (!context) {
    log::error("{}", context.error().message);
    if (stats::RenderDocCapture::loaded()) log::error("{}", stats::RenderDocCapture::unsupportedDeviceHint());
    return 1;
  }
  int result = 0;
  switch (options->command) {
    case app::Command::Ibl: result = app::runIbl(**context, *options); break;
    case app::Command::Bench: result = app::runBench(**context, *options); break;
    case app::Command::Render: result = app::runHeadless(**context, *options); break;
  }
  const auto& validation = (*context)->validation();
  if (options->validation && (validation.errors > 0 || validation.warnings > 0)) {
    log::error("validation reported {} errors and {} warnings", validation.errors.load(), validation.warnings.load());
    if (result == 0) result = 3;
  }
  return result;
}

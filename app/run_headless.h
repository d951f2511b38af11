// The application's modes: headless render (+ stats), the IBL inspection command, the benchmark, and the
// window (app/window/). Each returns the process exit code.
#pragma once

#include "app/options.h"
#include "gpu/context.h"

namespace salamander::app {

int runHeadless(gpu::GpuContext& context, const Options& options);
int runIbl(gpu::GpuContext& context, const Options& options);
int runBench(gpu::GpuContext& context, const Options& options);
// Returns -1 when no window can be opened (no display): the caller falls back to headless.
int runWindow(const Options& options);

}  // namespace salamander::app

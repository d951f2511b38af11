// Logging for the whole project: one spdlog logger, fmt-style formatting.
#pragma once

#include <spdlog/spdlog.h>

namespace salamander::log {
using spdlog::debug;
using spdlog::error;
using spdlog::info;
using spdlog::warn;
}  // namespace salamander::log

#include "core/check.h"

#include <atomic>

namespace salamander::detail {

namespace {
// Set by the GPU layer so that a fatal Vulkan error (device lost) can name the pass that was executing.
std::atomic<const char*> currentPassName{nullptr};
}  // namespace

void setCurrentPassName(const char* name) { currentPassName.store(name); }

void checkFailed(const char* expression, const char* file, int line, const char* message) {
  std::fprintf(stderr, "salamander: check failed: %s (%s) at %s:%d\n", message, expression, file, line);
  std::fflush(stderr);
  std::abort();
}

const char* vulkanResultName(int result) {
  switch (result) {
    case 0: return "VK_SUCCESS";
    case 1: return "VK_NOT_READY";
    case 2: return "VK_TIMEOUT";
    case 5: return "VK_INCOMPLETE";
    case -1: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case -2: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case -3: return "VK_ERROR_INITIALIZATION_FAILED";
    case -4: return "VK_ERROR_DEVICE_LOST";
    case -5: return "VK_ERROR_MEMORY_MAP_FAILED";
    case -6: return "VK_ERROR_LAYER_NOT_PRESENT";
    case -7: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case -8: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case -9: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case -10: return "VK_ERROR_TOO_MANY_OBJECTS";
    case -11: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case -13: return "VK_ERROR_UNKNOWN";
    case -1000000000: return "VK_ERROR_SURFACE_LOST_KHR";
    case 1000001003: return "VK_SUBOPTIMAL_KHR";
    case -1000001004: return "VK_ERROR_OUT_OF_DATE_KHR";
    default: return "VkResult(unknown)";
  }
}

void vulkanCheckFailed(int result, const char* expression, const char* file, int line) {
  const char* pass = currentPassName.load();
  std::fprintf(stderr, "salamander: Vulkan call failed with %s: %s at %s:%d%s%s\n", vulkanResultName(result),
               expression, file, line, pass ? "; last pass recorded: " : "", pass ? pass : "");
  std::fflush(stderr);
  std::abort();
}

}  // namespace salamander::detail

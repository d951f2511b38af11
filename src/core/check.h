// Always-on checks for programming errors (broken invariants, failed Vulkan calls that have no recovery).
// They stay in release builds: a renderer that silently continues after a broken invariant corrupts
// images or the GPU. Expected failures (files, bad assets, swapchain) use Result<T> instead.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace salamander::detail {
[[noreturn]] void checkFailed(const char* expression, const char* file, int line, const char* message);
const char* vulkanResultName(int result);
// Names the pass being recorded/executed, for fatal-error reports (device lost). Static strings only.
void setCurrentPassName(const char* name);
[[noreturn]] void vulkanCheckFailed(int result, const char* expression, const char* file, int line);
}  // namespace salamander::detail

#define SALAMANDER_CHECK(condition, message)                                              \
  do {                                                                                    \
    if (!(condition)) ::salamander::detail::checkFailed(#condition, __FILE__, __LINE__, message); \
  } while (false)

// Aborts with the VkResult's name, the call and where it was. Used for calls whose failure is not an
// expected condition; calls that can fail for expected reasons (swapchain, allocation) check results.
#define VK_CHECK(call)                                                                      \
  do {                                                                                      \
    const VkResult vk_check_result_ = (call);                                               \
    if (vk_check_result_ != VK_SUCCESS)                                                     \
      ::salamander::detail::vulkanCheckFailed(vk_check_result_, #call, __FILE__, __LINE__); \
  } while (false)

// 4 OUTPUT (present): the swapchain of a window surface, imported into the frame graph like any image.
//
// Synchronisation contract:
//   - one acquire semaphore per frame in flight: frame slot s acquires with acquireSemaphore[s]. The
//     FrameRing has waited for slot s's previous submission, which waited on that semaphore, so it is
//     unsignalled again. A successful acquire must always be followed by a submission that waits on it.
//   - one present ("render finished") semaphore per swapchain image: the frame that rendered image i
//     signals presentSemaphore[i] and the present waits on it. It is signalled again only after image i
//     was re-acquired, i.e. after the presentation engine finished with the previous present of image i.
//   - the image enters the graph in layout UNDEFINED with stages COLOR_ATTACHMENT_OUTPUT (the stage the
//     submission waits for the acquire semaphore in), so the first write's layout transition is ordered
//     after the acquire; the graph ends it in PRESENT_SRC (finalUse(Present)).
//
// Out-of-date and suboptimal swapchains and a 0x0 (minimised) window are expected: acquire() and
// present() report them as values and the caller calls recreate() with the window's current size.
// Recreation waits for the device to be idle (rare: resize, vsync toggle, fullscreen).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/result.h"
#include "frame/render_graph.h"
#include "gpu/resources.h"
#include "passes/common/frame_targets.h"

namespace salamander::output {

struct SwapchainOptions {
  bool vsync = true;                 // FIFO; off: MAILBOX, else IMMEDIATE, else FIFO
  std::uint32_t framesInFlight = 2;  // acquire semaphores
  // Preferred surface formats in order; the first supported one wins, else the surface's first.
  std::vector<VkFormat> preferredFormats = {VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB};
};

struct AcquiredImage {
  std::uint32_t imageIndex = 0;
  std::uint32_t frameSlot = 0;
  bool suboptimal = false;  // render and present it, then recreate
};

enum class PresentResult { Presented, NeedsRecreate };

class Swapchain {
 public:
  // Takes ownership of `surface` (destroyed with the swapchain, before the instance). Fails when the
  // context's queue cannot present to it. A 0x0 `framebufferExtent` creates no swapchain yet.
  static Result<std::unique_ptr<Swapchain>> create(gpu::GpuContext& context, VkSurfaceKHR surface,
                                                   VkExtent2D framebufferExtent, const SwapchainOptions& options);
  ~Swapchain();  // waits for the device, then destroys the swapchain and the surface
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Recreates the swapchain for the window's current framebuffer size. Returns false (and keeps no
  // swapchain) while that size is 0x0: the caller waits for events and tries again. Waits for the device.
  Result<bool> recreate(VkExtent2D framebufferExtent);
  // Takes effect at the next recreate(); returns whether that changes the present mode.
  bool setVsync(bool vsync);

  // nullopt: the swapchain is out of date (or absent); recreate and skip the frame.
  std::optional<AcquiredImage> acquire(std::uint32_t frameSlot);
  // Imports the acquired image into `graph` and requests it end in PRESENT_SRC.
  passes::TargetImage import(frame::RenderGraph& graph, const AcquiredImage& image) const;
  VkSemaphoreSubmitInfo acquireWait(const AcquiredImage& image) const;
  VkSemaphoreSubmitInfo presentSignal(const AcquiredImage& image) const;
  PresentResult present(const AcquiredImage& image);

  [[nodiscard]] bool valid() const { return swapchain_ != VK_NULL_HANDLE; }
  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] VkExtent2D extent() const { return extent_; }
  [[nodiscard]] VkPresentModeKHR presentMode() const { return presentMode_; }
  [[nodiscard]] bool vsync() const { return options_.vsync; }
  [[nodiscard]] std::uint32_t imageCount() const { return static_cast<std::uint32_t>(images_.size()); }
  // Whether images can be copied out (TRANSFER_SRC usage): the F12 screenshot.
  [[nodiscard]] bool readable() const { return readable_; }
  // Bumped by every recreation that made a new swapchain; users of its image views compare it.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }
  [[nodiscard]] std::vector<VkPresentModeKHR> supportedPresentModes() const;

 private:
  Swapchain(gpu::GpuContext& context, VkSurfaceKHR surface) : context_(context), surface_(surface) {}
  VkPresentModeKHR choosePresentMode() const;
  void destroyImages();

  gpu::GpuContext& context_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  SwapchainOptions options_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkExtent2D extent_{};
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  bool readable_ = false;
  std::uint64_t generation_ = 0;
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  std::vector<VkSemaphore> presentSemaphores_;  // per swapchain image
  std::vector<VkSemaphore> acquireSemaphores_;  // per frame in flight
};

const char* presentModeName(VkPresentModeKHR mode);

}  // namespace salamander::output

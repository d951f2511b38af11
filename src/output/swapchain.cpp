#include "output/swapchain.h"

#include <algorithm>

#include "core/check.h"
#include "core/log.h"

namespace salamander::output {

namespace {

VkSemaphore createBinarySemaphore(gpu::GpuContext& context, const std::string& name) {
  VkSemaphoreCreateInfo info{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(context.device(), &info, nullptr, &semaphore));
  context.setName(semaphore, VK_OBJECT_TYPE_SEMAPHORE, name);
  return semaphore;
}

VkSurfaceFormatKHR chooseFormat(const std::vector<VkSurfaceFormatKHR>& available, const std::vector<VkFormat>& preferred) {
  for (VkFormat format : preferred) {
    for (const VkSurfaceFormatKHR& candidate : available) {
      if (candidate.format == format && candidate.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return candidate;
    }
  }
  return available.front();
}

}  // namespace

const char* presentModeName(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR: return "fifo-relaxed";
    default: return "other";
  }
}

Result<std::unique_ptr<Swapchain>> Swapchain::create(gpu::GpuContext& context, VkSurfaceKHR surface,
                                                     VkExtent2D framebufferExtent, const SwapchainOptions& options) {
  std::unique_ptr<Swapchain> swapchain(new Swapchain(context, surface));
  swapchain->options_ = options;
  // The surface stays unnamed: it is an instance-level object, and lavapipe (Mesa 22.3) treats any
  // handle given to vkSetDebugUtilsObjectNameEXT as one of its device objects and crashes on a surface.
  VkBool32 supported = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.queueFamily(), surface, &supported));
  if (supported != VK_TRUE) {
    return makeError("the graphics queue of '{}' cannot present to this window", context.capabilities().deviceName);
  }
  for (std::uint32_t slot = 0; slot < options.framesInFlight; ++slot) {
    swapchain->acquireSemaphores_.push_back(createBinarySemaphore(context, "acquire semaphore " + std::to_string(slot)));
  }
  auto created = swapchain->recreate(framebufferExtent);
  if (!created) return created.error();
  return swapchain;
}

Swapchain::~Swapchain() {
  // Presents and frames may still use the images and semaphores; the surface must outlive the swapchain.
  context_.waitIdle();
  destroyImages();
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
  for (VkSemaphore semaphore : acquireSemaphores_) vkDestroySemaphore(context_.device(), semaphore, nullptr);
  if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
}

void Swapchain::destroyImages() {
  for (VkImageView view : views_) vkDestroyImageView(context_.device(), view, nullptr);
  for (VkSemaphore semaphore : presentSemaphores_) vkDestroySemaphore(context_.device(), semaphore, nullptr);
  views_.clear();
  presentSemaphores_.clear();
  images_.clear();
}

std::vector<VkPresentModeKHR> Swapchain::supportedPresentModes() const {
  std::uint32_t count = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context_.physicalDevice(), surface_, &count, nullptr));
  std::vector<VkPresentModeKHR> modes(count);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(context_.physicalDevice(), surface_, &count, modes.data()));
  return modes;
}

VkPresentModeKHR Swapchain::choosePresentMode() const {
  if (options_.vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always supported
  const std::vector<VkPresentModeKHR> modes = supportedPresentModes();
  for (VkPresentModeKHR preferred : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
    if (std::find(modes.begin(), modes.end(), preferred) != modes.end()) return preferred;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

bool Swapchain::setVsync(bool vsync) {
  options_.vsync = vsync;
  return choosePresentMode() != presentMode_;
}

Result<bool> Swapchain::recreate(VkExtent2D framebufferExtent) {
  // Old images may still be rendered to or presented: wait before destroying anything that names them.
  context_.waitIdle();
  VkSurfaceCapabilitiesKHR capabilities{};
  const VkResult capabilityResult =
      vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_, &capabilities);
  if (capabilityResult == VK_ERROR_SURFACE_LOST_KHR) return makeError("the window surface was lost");
  VK_CHECK(capabilityResult);
  VkExtent2D extent = capabilities.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface follows the swapchain: use the framebuffer size
    extent.width = std::clamp(framebufferExtent.width, capabilities.minImageExtent.width, capabilities.maxImageExtent.width);
    extent.height =
        std::clamp(framebufferExtent.height, capabilities.minImageExtent.height, capabilities.maxImageExtent.height);
  }
  const bool minimized = framebufferExtent.width == 0 || framebufferExtent.height == 0 || extent.width == 0 ||
                         extent.height == 0 || capabilities.maxImageExtent.width == 0;
  if (minimized) {
    // Nothing can be presented at 0x0; the previous swapchain is of no further use.
    destroyImages();
    if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(context_.device(), swapchain_, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    extent_ = {0, 0};
    return false;
  }

  std::uint32_t formatCount = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physicalDevice(), surface_, &formatCount, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(formatCount);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(context_.physicalDevice(), surface_, &formatCount, formats.data()));
  if (formats.empty()) return makeError("the window surface reports no formats");
  const VkSurfaceFormatKHR surfaceFormat = chooseFormat(formats, options_.preferredFormats);

  std::uint32_t imageCount = capabilities.minImageCount + 1;
  if (capabilities.maxImageCount != 0) imageCount = std::min(imageCount, capabilities.maxImageCount);
  readable_ = (capabilities.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  VkCompositeAlphaFlagBitsKHR compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if ((capabilities.supportedCompositeAlpha & compositeAlpha) == 0) {
    for (VkCompositeAlphaFlagBitsKHR candidate : {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                                  VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR}) {
      if (capabilities.supportedCompositeAlpha & candidate) {
        compositeAlpha = candidate;
        break;
      }
    }
  }
  const VkPresentModeKHR presentMode = choosePresentMode();
  const VkSwapchainKHR oldSwapchain = swapchain_;
  VkSwapchainCreateInfoKHR info{
      .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
      .surface = surface_,
      .minImageCount = imageCount,
      .imageFormat = surfaceFormat.format,
      .imageColorSpace = surfaceFormat.colorSpace,
      .imageExtent = extent,
      .imageArrayLayers = 1,
      .imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (readable_ ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_SRC_BIT} : VkImageUsageFlags{0}),
      .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
      .preTransform = capabilities.currentTransform,
      .compositeAlpha = compositeAlpha,
      .presentMode = presentMode,
      .clipped = VK_TRUE,
      .oldSwapchain = oldSwapchain,
  };
  VkSwapchainKHR created = VK_NULL_HANDLE;
  const VkResult result = vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created);
  // The old swapchain is retired either way; the device is idle, so it can go now.
  destroyImages();
  if (oldSwapchain != VK_NULL_HANDLE) vkDestroySwapchainKHR(context_.device(), oldSwapchain, nullptr);
  swapchain_ = VK_NULL_HANDLE;
  if (result != VK_SUCCESS) return makeError("cannot create the swapchain ({})", detail::vulkanResultName(result));
  swapchain_ = created;
  context_.setName(swapchain_, VK_OBJECT_TYPE_SWAPCHAIN_KHR, "swapchain");
  format_ = surfaceFormat.format;
  colorSpace_ = surfaceFormat.colorSpace;
  extent_ = extent;
  presentMode_ = presentMode;
  ++generation_;

  std::uint32_t count = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, nullptr));
  images_.resize(count);
  VK_CHECK(vkGetSwapchainImagesKHR(context_.device(), swapchain_, &count, images_.data()));
  for (std::uint32_t index = 0; index < count; ++index) {
    const std::string suffix = std::to_string(index);
    context_.setName(images_[index], VK_OBJECT_TYPE_IMAGE, "swapchain image " + suffix);
    VkImageViewCreateInfo viewInfo{
        .sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
        .image = images_[index],
        .viewType = VK_IMAGE_VIEW_TYPE_2D,
        .format = format_,
        .subresourceRange = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .levelCount = 1, .layerCount = 1},
    };
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context_.device(), &viewInfo, nullptr, &view));
    context_.setName(view, VK_OBJECT_TYPE_IMAGE_VIEW, "swapchain view " + suffix);
    views_.push_back(view);
    presentSemaphores_.push_back(createBinarySemaphore(context_, "present semaphore " + suffix));
  }
  log::info("swapchain {}x{}, {} images, format {}, present mode {}", extent_.width, extent_.height, count,
            static_cast<int>(format_), presentModeName(presentMode_));
  return true;
}

std::optional<AcquiredImage> Swapchain::acquire(std::uint32_t frameSlot) {
  SALAMANDER_CHECK(frameSlot < acquireSemaphores_.size(), "frame slot out of range");
  if (swapchain_ == VK_NULL_HANDLE) return std::nullopt;
  std::uint32_t index = 0;
  const VkResult result = vkAcquireNextImageKHR(context_.device(), swapchain_, UINT64_MAX,
                                                acquireSemaphores_[frameSlot], VK_NULL_HANDLE, &index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;  // nothing signalled; recreate
  if (result != VK_SUBOPTIMAL_KHR) VK_CHECK(result);
  return AcquiredImage{.imageIndex = index, .frameSlot = frameSlot, .suboptimal = result == VK_SUBOPTIMAL_KHR};
}

passes::TargetImage Swapchain::import(frame::RenderGraph& graph, const AcquiredImage& image) const {
  const frame::ImageHandle handle = graph.importImage({
      .name = "swapchain image " + std::to_string(image.imageIndex),
      .image = images_[image.imageIndex],
      .range = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .levelCount = 1, .layerCount = 1},
      // Contents are discarded; the first access must come after the acquire semaphore's wait stage.
      .initial = {.layout = VK_IMAGE_LAYOUT_UNDEFINED,
                  .stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  .access = VK_ACCESS_2_NONE},
  });
  graph.finalUse(handle, frame::Use::Present);
  return {.handle = handle, .image = images_[image.imageIndex], .view = views_[image.imageIndex], .format = format_};
}

VkSemaphoreSubmitInfo Swapchain::acquireWait(const AcquiredImage& image) const {
  return {.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
          .semaphore = acquireSemaphores_[image.frameSlot],
          .stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT};
}

VkSemaphoreSubmitInfo Swapchain::presentSignal(const AcquiredImage& image) const {
  // After every command of the frame, including the graph's final transition to PRESENT_SRC.
  return {.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
          .semaphore = presentSemaphores_[image.imageIndex],
          .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT};
}

PresentResult Swapchain::present(const AcquiredImage& image) {
  const VkPresentInfoKHR info{
      .sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
      .waitSemaphoreCount = 1,
      .pWaitSemaphores = &presentSemaphores_[image.imageIndex],
      .swapchainCount = 1,
      .pSwapchains = &swapchain_,
      .pImageIndices = &image.imageIndex,
  };
  const VkResult result = vkQueuePresentKHR(context_.queue(), &info);
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return PresentResult::NeedsRecreate;
  VK_CHECK(result);
  return image.suboptimal ? PresentResult::NeedsRecreate : PresentResult::Presented;
}

}  // namespace salamander::output

#include "output/offscreen_target.h"

#include <cstring>

#include "core/check.h"

namespace salamander::output {

namespace {
std::uint32_t bytesPerPixel(VkFormat format) { return format == VK_FORMAT_R32G32B32A32_SFLOAT ? 16u : 4u; }
}  // namespace

Result<OffscreenTarget> OffscreenTarget::create(gpu::GpuContext& context, VkExtent2D extent, VkFormat format) {
  SALAMANDER_CHECK(format == VK_FORMAT_R8G8B8A8_SRGB || format == VK_FORMAT_R8G8B8A8_UNORM ||
                       format == VK_FORMAT_R32G32B32A32_SFLOAT,
                   "unsupported offscreen format");
  OffscreenTarget target;
  // 8-bit outputs are storage images too (the compute tone map, passes/tonemap), sRGB through a UNORM view.
  const bool eightBit = format != VK_FORMAT_R32G32B32A32_SFLOAT;
  auto image = gpu::Image::create(
      context, {.format = format,
                .extent = extent,
                .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                         (eightBit ? VkImageUsageFlags(VK_IMAGE_USAGE_STORAGE_BIT) : 0u),
                .category = gpu::MemoryCategory::RenderTargets,
                .name = "offscreen output",
                .storageViewFormat = format == VK_FORMAT_R8G8B8A8_SRGB ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_UNDEFINED});
  if (!image) return image.error();
  target.image_ = std::move(image).value();
  auto buffer = gpu::Buffer::create(context, {.size = VkDeviceSize{extent.width} * extent.height * bytesPerPixel(format),
                                              .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              .memory = gpu::MemoryUsage::Readback,
                                              .category = gpu::MemoryCategory::Staging,
                                              .name = "output readback"});
  if (!buffer) return buffer.error();
  target.readback_ = std::move(buffer).value();
  return target;
}

passes::TargetImage OffscreenTarget::import(frame::RenderGraph& graph) {
  frame::AccessState initial = lastState_;
  initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;
  handle_ = graph.importImage({.name = image_.name(), .image = image_.handle(), .range = image_.fullRange(),
                               .initial = initial});
  const bool storage = image_.format() != VK_FORMAT_R32G32B32A32_SFLOAT;
  return {.handle = handle_,
          .image = image_.handle(),
          .view = image_.view(),
          .storageView = storage ? image_.storageView() : VK_NULL_HANDLE,
          .format = image_.format()};
}

void OffscreenTarget::addReadback(frame::RenderGraph& graph, bool enabled) {
  if (!enabled) return;
  readbackHandle_ = graph.importBuffer({.name = "output readback", .buffer = readback_.handle(),
                                        .size = readback_.size(), .initial = readbackState_});
  graph.addPass("readback", {{handle_, frame::Use::TransferSource}}, {{readbackHandle_, frame::Use::TransferDestination}},
                [this](VkCommandBuffer commandBuffer) {
                  VkBufferImageCopy region{
                      .imageSubresource = {.aspectMask = VK_IMAGE_ASPECT_COLOR_BIT, .layerCount = 1},
                      .imageExtent = {image_.extent().width, image_.extent().height, 1},
                  };
                  vkCmdCopyImageToBuffer(commandBuffer, image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                         readback_.handle(), 1, &region);
                });
  // Makes the copy visible to the host once the frame's submission has completed.
  graph.addPass("readback host visibility", {}, {{readbackHandle_, frame::Use::HostRead}}, [](VkCommandBuffer) {});
}

void OffscreenTarget::finishFrame(const frame::RenderGraph& graph) {
  lastState_ = graph.finalState(handle_);
  if (readbackHandle_.valid()) readbackState_ = {.stages = VK_PIPELINE_STAGE_2_HOST_BIT, .access = VK_ACCESS_2_HOST_READ_BIT};
  readbackHandle_ = {};
}

ReadbackImage OffscreenTarget::read() const {
  readback_.invalidate();
  ReadbackImage image{.width = image_.extent().width, .height = image_.extent().height};
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  if (image_.format() == VK_FORMAT_R32G32B32A32_SFLOAT) {
    image.rgbaFloat.resize(pixels * 4);
    std::memcpy(image.rgbaFloat.data(), readback_.mapped(), pixels * 16);
  } else {
    image.rgba8.assign(readback_.mapped(), readback_.mapped() + pixels * 4);
  }
  return image;
}

}  // namespace salamander::output

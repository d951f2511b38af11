#include "gpu/upload.h"
#include "gpu/device_commands.h"

#include <algorithm>
#include <cstring>

#include "core/check.h"

namespace salamander::gpu {

std::uint32_t mipCountFor(VkExtent2D extent) {
  std::uint32_t levels = 1;
  for (std::uint32_t size = std::max(extent.width, extent.height); size > 1; size >>= 1) ++levels;
  return levels;
}

Uploader::Uploader(GpuContext& context, VkDeviceSize ringBytes) : context_(context) {
  auto ring = Buffer::create(context, {.size = ringBytes,
                                       .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                       .memory = MemoryUsage::Upload,
                                       .category = MemoryCategory::Staging,
                                       .name = "staging ring"});
  // Without a ring (GPU memory exhausted, an expected failure) every upload gets its own staging buffer in
  // reserve(): the first one that does not fit either fails with the allocator's message, as a value.
  if (ring.ok()) ring_ = std::move(ring).value();
  VkCommandPoolCreateInfo poolInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
      .flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
      .queueFamilyIndex = context.queueFamily(),
  };
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &pool));
  context.setName(pool, VK_OBJECT_TYPE_COMMAND_POOL, "upload pool");
  pool_ = UniqueCommandPool(context, pool, vkDestroyCommandPool);
  VkCommandBufferAllocateInfo allocateInfo{
      .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
      .commandPool = pool,
      .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
      .commandBufferCount = 1,
  };
  VK_CHECK(vkAllocateCommandBuffers(context.device(), &allocateInfo, &commandBuffer_));
  context.setName(commandBuffer_, VK_OBJECT_TYPE_COMMAND_BUFFER, "upload commands");
}

Uploader::~Uploader() { flush(); }

VkCommandBuffer Uploader::commands() {
  if (!recording_) {
    // The previous batch was waited for in flush(), so the command buffer is free to reset.
    VkCommandBufferBeginInfo beginInfo{
        .sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT,
    };
    VK_CHECK(vkBeginCommandBuffer(commandBuffer_, &beginInfo));
    recording_ = true;
  }
  return commandBuffer_;
}

void Uploader::flush() {
  if (!recording_) return;
  VK_CHECK(vkEndCommandBuffer(commandBuffer_));
  ringReleaseValue_ = context_.submit({commandBuffer_}, {}, {}, "upload");
  recording_ = false;
  // Load-time uploads wait here; this also makes the command buffer and the ring reusable.
  context_.waitFor(ringReleaseValue_);
  head_ = 0;
  oversizedStaging_.clear();
  context_.collectGarbage();
}

Result<VkDeviceSize> Uploader::reserve(VkDeviceSize size, VkDeviceSize alignment, const Buffer** stagingBuffer) {
  if (size > ring_.size() || !ring_) {
    auto staging = Buffer::create(context_, {.size = size,
                                             .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                             .memory = MemoryUsage::Upload,
                                             .category = MemoryCategory::Staging,
                                             .name = "oversized staging"});
    if (!staging) return staging.error();
    oversizedStaging_.push_back(std::move(staging).value());
    *stagingBuffer = &oversizedStaging_.back();
    return VkDeviceSize{0};
  }
  VkDeviceSize offset = (head_ + alignment - 1) / alignment * alignment;
  if (offset + size > ring_.size()) {
    flush();  // waits for the copies that read the ring, so it can start over
    offset = 0;
  }
  head_ = offset + size;
  *stagingBuffer = &ring_;
  return offset;
}

Status Uploader::uploadBuffer(const Buffer& destination, VkDeviceSize destinationOffset,
                              std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return success();
  SALAMANDER_CHECK(destinationOffset + bytes.size() <= destination.size(), "upload past the end of a buffer");
  const Buffer* staging = nullptr;
  auto offset = reserve(bytes.size(), 16, &staging);
  if (!offset) return offset.error();
  std::memcpy(staging->mapped() + *offset, bytes.data(), bytes.size());
  staging->flush(*offset, bytes.size());
  VkBufferCopy region{.srcOffset = *offset, .dstOffset = destinationOffset, .size = bytes.size()};
  vkCmdCopyBuffer(commands(), staging->handle(), destination.handle(), 1, &region);
  bytesUploaded_ += bytes.size();
  // Later users (vertex pulling, index fetch, uniform reads) happen after flush()'s wait: no barrier needed
  // beyond the queue submission order, which the frame's first submission follows.
  return success();
}

Status Uploader::uploadImage(const Image& destination, std::span<const std::uint8_t> pixels, bool generateMips) {
  const Buffer* staging = nullptr;
  auto offset = reserve(pixels.size(), 16, &staging);
  if (!offset) return offset.error();
  std::memcpy(staging->mapped() + *offset, pixels.data(), pixels.size());
  staging->flush(*offset, pixels.size());
  VkCommandBuffer commandBuffer = commands();
  const VkImageSubresourceRange all = destination.fullRange();
  const std::uint32_t mips = destination.mipLevels();
  const std::uint32_t layers = destination.layers();

  auto barrier = [&](std::uint32_t baseMip, std::uint32_t mipCount, VkImageLayout from, VkImageLayout to,
                     VkPipelineStageFlags2 sourceStage, VkAccessFlags2 sourceAccess, VkPipelineStageFlags2 destinationStage,
                     VkAccessFlags2 destinationAccess) {
    VkImageMemoryBarrier2 imageBarrier{
        .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
        .srcStageMask = sourceStage,
        .srcAccessMask = sourceAccess,
        .dstStageMask = destinationStage,
        .dstAccessMask = destinationAccess,
        .oldLayout = from,
        .newLayout = to,
        .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
        .image = destination.handle(),
        .subresourceRange = {.aspectMask = all.aspectMask, .baseMipLevel = baseMip, .levelCount = mipCount,
                             .baseArrayLayer = 0, .layerCount = layers},
    };
    VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1,
                                .pImageMemoryBarriers = &imageBarrier};
    gpu::deviceCommands().pipelineBarrier2(commandBuffer, &dependency);
  };

  // ALL_TRANSFER: the copy writes mip 0 and the blits below write the other mips.
  barrier(0, mips, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
          VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkBufferImageCopy copy{
      .bufferOffset = *offset,
      .imageSubresource = {.aspectMask = all.aspectMask, .mipLevel = 0, .baseArrayLayer = 0, .layerCount = layers},
      .imageExtent = {destination.extent().width, destination.extent().height, 1},
  };
  vkCmdCopyBufferToImage(commandBuffer, staging->handle(), destination.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         1, &copy);
  std::int32_t width = static_cast<std::int32_t>(destination.extent().width);
  std::int32_t height = static_cast<std::int32_t>(destination.extent().height);
  const std::uint32_t generated = generateMips ? mips : 1;
  for (std::uint32_t mip = 1; mip < generated; ++mip) {
    barrier(mip - 1, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
            VK_ACCESS_2_TRANSFER_READ_BIT);
    const std::int32_t nextWidth = std::max(1, width / 2);
    const std::int32_t nextHeight = std::max(1, height / 2);
    VkImageBlit2 region{
        .sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2,
        .srcSubresource = {.aspectMask = all.aspectMask, .mipLevel = mip - 1, .baseArrayLayer = 0, .layerCount = layers},
        .srcOffsets = {{0, 0, 0}, {width, height, 1}},
        .dstSubresource = {.aspectMask = all.aspectMask, .mipLevel = mip, .baseArrayLayer = 0, .layerCount = layers},
        .dstOffsets = {{0, 0, 0}, {nextWidth, nextHeight, 1}},
    };
    VkBlitImageInfo2 blit{
        .sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2,
        .srcImage = destination.handle(),
        .srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
        .dstImage = destination.handle(),
        .dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
        .regionCount = 1,
        .pRegions = &region,
        .filter = VK_FILTER_LINEAR,
    };
    gpu::deviceCommands().blitImage2(commandBuffer, &blit);
    width = nextWidth;
    height = nextHeight;
  }
  // Mips 0..generated-2 are TRANSFER_SRC, the last generated one (and any not generated) TRANSFER_DST.
  if (generated > 1) {
    barrier(0, generated - 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
            VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  }
  barrier(generated - 1, mips - (generated - 1), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  bytesUploaded_ += pixels.size();
  return success();
}

UniqueSampler createSampler(GpuContext& context, const SamplerDescription& description) {
  // Not on lavapipe: its anisotropic filtering runs in software and makes textured renders many times slower;
  // the tests that run there compare images, not filtering quality.
  const bool anisotropy =
      description.anisotropy && context.capabilities().samplerAnisotropy && !context.capabilities().isLavapipe;
  VkSamplerCreateInfo info{
      .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
      .magFilter = description.magFilter,
      .minFilter = description.minFilter,
      .mipmapMode = description.mipmapMode,
      .addressModeU = description.addressU,
      .addressModeV = description.addressV,
      .addressModeW = description.addressV,
      .anisotropyEnable = anisotropy,
      .maxAnisotropy = anisotropy ? std::min(8.0f, context.capabilities().maxAnisotropy) : 1.0f,
      .compareEnable = description.compareLessOrEqual,
      .compareOp = description.compareLessOrEqual ? VK_COMPARE_OP_LESS_OR_EQUAL : VK_COMPARE_OP_ALWAYS,
      .minLod = 0.0f,
      .maxLod = description.maxLod,
      .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE,
  };
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(context.device(), &info, nullptr, &sampler));
  context.setName(sampler, VK_OBJECT_TYPE_SAMPLER, description.name);
  return UniqueSampler(context, sampler, vkDestroySampler);
}

}  // namespace salamander::gpu

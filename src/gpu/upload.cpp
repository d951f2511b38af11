#include "gpu/upload.h"
#include "gpu/device_commands.h"

#include <algorithm>
#include <cstring>
#include <utility>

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

Status Uploader::uploadImage(const Image& destination, std::span<const std::uint8_t> levelZero, bool generateMips) {
  SALAMANDER_CHECK(!generateMips, "the uploader no longer generates mips; pass them (scene/mip_chain.h)");
  return uploadImage(destination, levelZero, std::span<const std::uint8_t>{});
}

Status Uploader::uploadImage(const Image& destination, std::span<const std::uint8_t> levelZero,
                             std::span<const std::uint8_t> laterLevels) {
  return uploadImage(destination, levelZero.size(), laterLevels.size(), [&](std::span<std::uint8_t> staging) {
    std::memcpy(staging.data(), levelZero.data(), levelZero.size());
    if (!laterLevels.empty()) std::memcpy(staging.data() + levelZero.size(), laterLevels.data(), laterLevels.size());
    return success();
  });
}

Status Uploader::uploadImage(const Image& destination, std::uint64_t levelZeroBytes, std::uint64_t laterLevelsBytes,
                             const StagingFill& fill) {
  const VkImageSubresourceRange all = destination.fullRange();
  const std::uint32_t mips = destination.mipLevels();
  const std::uint32_t layers = destination.layers();
  const VkExtent2D extent = destination.extent();
  const std::uint64_t texels = std::uint64_t{extent.width} * extent.height * layers;
  SALAMANDER_CHECK(texels > 0 && levelZeroBytes > 0 && levelZeroBytes % texels == 0,
                   "mip 0 does not match the image's size");
  const std::uint64_t texelBytes = levelZeroBytes / texels;
  // One region a level given; the levels follow each other in staging as they do in the two spans.
  std::vector<VkBufferImageCopy> regions;
  std::uint64_t levelOffset = 0;
  for (std::uint32_t mip = 0; mip < mips && levelOffset < levelZeroBytes + laterLevelsBytes; ++mip) {
    const std::uint32_t width = std::max(1u, extent.width >> mip);
    const std::uint32_t height = std::max(1u, extent.height >> mip);
    regions.push_back({
        .bufferOffset = levelOffset,  // made absolute below
        .imageSubresource = {.aspectMask = all.aspectMask, .mipLevel = mip, .baseArrayLayer = 0, .layerCount = layers},
        .imageExtent = {width, height, 1},
    });
    levelOffset += std::uint64_t{width} * height * layers * texelBytes;
  }
  SALAMANDER_CHECK(levelOffset == levelZeroBytes + laterLevelsBytes,
                   "the mip levels given do not end at a level's end");

  const Buffer* staging = nullptr;
  auto offset = reserve(levelOffset, 16, &staging);
  if (!offset) return offset.error();
  SALAMANDER_TRY(fill({staging->mapped() + *offset, static_cast<std::size_t>(levelOffset)}));
  staging->flush(*offset, levelOffset);
  for (VkBufferImageCopy& region : regions) region.bufferOffset += *offset;
  VkCommandBuffer commandBuffer = commands();

  // Over every mip and layer.
  auto barrier = [&](VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 sourceStage,
                     VkAccessFlags2 sourceAccess, VkPipelineStageFlags2 destinationStage,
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
        .subresourceRange = {.aspectMask = all.aspectMask, .baseMipLevel = 0, .levelCount = mips,
                             .baseArrayLayer = 0, .layerCount = layers},
    };
    VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1,
                                .pImageMemoryBarriers = &imageBarrier};
    gpu::deviceCommands().pipelineBarrier2(commandBuffer, &dependency);
  };

  // Every mip to TRANSFER_DST (those not given too: one range, and their contents are the caller's), the
  // copy, then every mip to SHADER_READ_ONLY for the material and environment samplers.
  barrier(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
          VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  vkCmdCopyBufferToImage(commandBuffer, staging->handle(), destination.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         static_cast<std::uint32_t>(regions.size()), regions.data());
  barrier(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
          VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  bytesUploaded_ += levelOffset;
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

UniqueSampler createTexelSampler(GpuContext& context, std::string name) {
  return createSampler(context, {.magFilter = VK_FILTER_NEAREST,
                                 .minFilter = VK_FILTER_NEAREST,
                                 .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                 .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                 .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                 .maxLod = 0.0f,
                                 .name = std::move(name)});
}

}  // namespace salamander::gpu

// gpu::Uploader on lavapipe, validation on: every mip level given arrives bit-exact, whether copied from
// spans or written into staging by a StagingFill (how cached textures arrive, upload/gpu_scene.cpp), through
// the ring and through a one-off staging buffer for data larger than the ring; a fill that fails returns its
// error and records nothing, and the uploader goes on working after it.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gpu/device_commands.h"
#include "gpu/resources.h"
#include "gpu/upload.h"
#include "support/gpu_test_support.h"

namespace salamander::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Mips 0..levels-1 of a width x height RGBA8 image, each byte depending on its level and position.
Bytes levelBytes(std::uint32_t width, std::uint32_t height, std::uint32_t levels, std::uint8_t seed) {
  Bytes bytes;
  for (std::uint32_t level = 0; level < levels; ++level) {
    const std::size_t size = std::size_t{std::max(1u, width >> level)} * std::max(1u, height >> level) * 4;
    for (std::size_t index = 0; index < size; ++index) {
      bytes.push_back(static_cast<std::uint8_t>(index * 7 + level * 31 + seed));
    }
  }
  return bytes;
}

class UploaderTest : public GpuTest {
 protected:
  gpu::Image createImage(std::uint32_t width, std::uint32_t height, const char* name) {
    const VkExtent2D extent{width, height};
    auto image = gpu::Image::create(context(), {.format = VK_FORMAT_R8G8B8A8_UNORM,
                                                .extent = extent,
                                                .mipLevels = gpu::mipCountFor(extent),
                                                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                                .category = gpu::MemoryCategory::Textures,
                                                .name = name});
    EXPECT_TRUE(image.ok()) << image.error().message;
    return std::move(image).value();
  }

  // Every mip of `image` (SHADER_READ_ONLY after an upload), tightly packed as the uploader takes them.
  Bytes readBack(const gpu::Image& image) {
    const VkExtent2D extent = image.extent();
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize offset = 0;
    for (std::uint32_t mip = 0; mip < image.mipLevels(); ++mip) {
      const std::uint32_t width = std::max(1u, extent.width >> mip);
      const std::uint32_t height = std::max(1u, extent.height >> mip);
      regions.push_back({.bufferOffset = offset,
                         .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, 1},
                         .imageExtent = {width, height, 1}});
      offset += VkDeviceSize{width} * height * 4;
    }
    auto buffer = gpu::Buffer::create(context(), {.size = offset,
                                                  .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                  .memory = gpu::MemoryUsage::Readback,
                                                  .category = gpu::MemoryCategory::Other,
                                                  .name = "uploader test readback"});
    EXPECT_TRUE(buffer.ok());
    auto barrier = [&](VkCommandBuffer commands, VkImageLayout from, VkImageLayout to) {
      VkImageMemoryBarrier2 imageBarrier{
          .sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
          .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
          .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
          .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
          .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
          .oldLayout = from,
          .newLayout = to,
          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
          .image = image.handle(),
          .subresourceRange = image.fullRange(),
      };
      const VkDependencyInfo dependency{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1,
                                        .pImageMemoryBarriers = &imageBarrier};
      gpu::deviceCommands().pipelineBarrier2(commands, &dependency);
    };
    context().immediateSubmit(
        [&](VkCommandBuffer commands) {
          barrier(commands, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
          vkCmdCopyImageToBuffer(commands, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer->handle(),
                                 static_cast<std::uint32_t>(regions.size()), regions.data());
          barrier(commands, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        },
        "uploader test readback");
    buffer->invalidate();
    return Bytes(buffer->mapped(), buffer->mapped() + offset);
  }
};

TEST_F(UploaderTest, EveryLevelArrivesFromSpansAndFromAFill) {
  constexpr std::uint32_t kWidth = 37;  // odd sizes: levels of 18x9, 9x4, ... 1x1
  constexpr std::uint32_t kHeight = 19;
  const std::uint32_t levels = gpu::mipCountFor({kWidth, kHeight});
  const Bytes spans = levelBytes(kWidth, kHeight, levels, 1);
  const Bytes filled = levelBytes(kWidth, kHeight, levels, 2);
  const std::size_t levelZero = std::size_t{kWidth} * kHeight * 4;
  gpu::Image fromSpans = createImage(kWidth, kHeight, "from spans");
  gpu::Image fromFill = createImage(kWidth, kHeight, "from a fill");
  {
    gpu::Uploader uploader(context());
    ASSERT_TRUE(uploader.uploadImage(fromSpans, std::span(spans).first(levelZero), std::span(spans).subspan(levelZero)).ok());
    std::size_t staged = 0;
    ASSERT_TRUE(uploader
                    .uploadImage(fromFill, levelZero, filled.size() - levelZero,
                                 [&](std::span<std::uint8_t> staging) {
                                   staged = staging.size();
                                   std::memcpy(staging.data(), filled.data(), filled.size());
                                   return success();
                                 })
                    .ok());
    EXPECT_EQ(staged, filled.size()) << "the fill gets exactly the bytes of the levels";
    EXPECT_EQ(uploader.bytesUploaded(), spans.size() + filled.size());
  }  // the destructor flushes and waits
  EXPECT_EQ(readBack(fromSpans), spans);
  EXPECT_EQ(readBack(fromFill), filled);
}

TEST_F(UploaderTest, AFailedFillRecordsNothingAndLargerThanTheRingStillArrives) {
  constexpr std::uint32_t kSize = 64;  // 21.3 KiB with its mips, over the 16 KiB ring below
  const std::uint32_t levels = gpu::mipCountFor({kSize, kSize});
  const Bytes pixels = levelBytes(kSize, kSize, levels, 3);
  const std::size_t levelZero = std::size_t{kSize} * kSize * 4;
  gpu::Image failed = createImage(kSize, kSize, "failed fill");
  gpu::Image large = createImage(kSize, kSize, "larger than the ring");
  {
    gpu::Uploader uploader(context(), 16u << 10);
    const Status status = uploader.uploadImage(failed, levelZero, pixels.size() - levelZero,
                                               [](std::span<std::uint8_t>) { return Status(makeError("disk on fire")); });
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message, "disk on fire");
    EXPECT_EQ(uploader.bytesUploaded(), 0u) << "nothing may be recorded for a failed fill";
    ASSERT_TRUE(uploader
                    .uploadImage(large, levelZero, pixels.size() - levelZero,
                                 [&](std::span<std::uint8_t> staging) {
                                   std::memcpy(staging.data(), pixels.data(), pixels.size());
                                   return success();
                                 })
                    .ok());
  }
  EXPECT_EQ(readBack(large), pixels);
}

}  // namespace
}  // namespace salamander::test

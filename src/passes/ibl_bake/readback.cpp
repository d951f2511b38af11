#include "passes/ibl_bake/readback.h"

#include <algorithm>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

namespace salamander::passes {

namespace {

struct FormatLayout {
  std::uint32_t channels = 0;
  bool halfFloat = false;
};

bool layoutFor(VkFormat format, FormatLayout* layout) {
  switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT: *layout = {4, true}; return true;
    case VK_FORMAT_R16G16_SFLOAT: *layout = {2, true}; return true;
    case VK_FORMAT_R32G32B32A32_SFLOAT: *layout = {4, false}; return true;
    default: return false;
  }
}

}  // namespace

frame::AccessState environmentReadState() {
  return {.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
          .stages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
          .access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
}

std::vector<float> ImageReadback::layerRgba(std::uint32_t layer) const {
  const std::size_t texels = static_cast<std::size_t>(width) * height;
  std::vector<float> rgba(texels * 4);
  for (std::size_t texel = 0; texel < texels; ++texel) {
    const float* source = values.data() + (static_cast<std::size_t>(layer) * texels + texel) * channels;
    for (std::uint32_t channel = 0; channel < 4; ++channel) {
      rgba[texel * 4 + channel] = channel < channels ? source[channel] : (channel == 3 ? 1.0f : 0.0f);
    }
  }
  return rgba;
}

Result<ImageReadback> readImage(gpu::GpuContext& context, const gpu::Image& image, std::uint32_t mip,
                                std::uint32_t baseLayer, std::uint32_t layerCount) {
  FormatLayout format;
  if (!layoutFor(image.format(), &format)) {
    return makeError("readImage: unsupported format {} of '{}'", static_cast<int>(image.format()), image.name());
  }
  if (mip >= image.mipLevels() || layerCount == 0 || baseLayer + layerCount > image.layers()) {
    return makeError("readImage: mip {} layers {}+{} out of range for '{}'", mip, baseLayer, layerCount,
                     image.name());
  }
  ImageReadback result{.width = std::max(1u, image.extent().width >> mip),
                       .height = std::max(1u, image.extent().height >> mip),
                       .layers = layerCount,
                       .channels = format.channels};
  const std::size_t sampleCount =
      static_cast<std::size_t>(result.width) * result.height * layerCount * format.channels;
  const VkDeviceSize bytes = sampleCount * (format.halfFloat ? 2 : 4);
  auto buffer = gpu::Buffer::create(context, {.size = bytes,
                                              .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              .memory = gpu::MemoryUsage::Readback,
                                              .category = gpu::MemoryCategory::Staging,
                                              .name = fmt::format("{} readback", image.name())});
  if (!buffer) return buffer.error();

  frame::RenderGraph graph;
  graph.setLabelFunctions(context.beginLabelFunction(), context.endLabelFunction());
  const frame::ImageHandle source = graph.importImage(
      {.name = image.name(),
       .image = image.handle(),
       .range = {.aspectMask = image.aspect(), .baseMipLevel = mip, .levelCount = 1, .baseArrayLayer = baseLayer,
                 .layerCount = layerCount},
       .initial = environmentReadState()});
  const frame::BufferHandle destination =
      graph.importBuffer({.name = "readback", .buffer = buffer->handle(), .size = bytes, .initial = {}});
  const VkBuffer bufferHandle = buffer->handle();
  graph.addPass("ibl readback", {{source, frame::Use::TransferSource}},
                {{destination, frame::Use::TransferDestination}},
                [&](VkCommandBuffer commandBuffer) {
                  VkBufferImageCopy region{
                      .bufferOffset = 0,
                      .imageSubresource = {.aspectMask = image.aspect(), .mipLevel = mip, .baseArrayLayer = baseLayer,
                                           .layerCount = layerCount},
                      .imageExtent = {result.width, result.height, 1},
                  };
                  vkCmdCopyImageToBuffer(commandBuffer, image.handle(),
                                         frame::accessState(frame::Use::TransferSource).layout, bufferHandle, 1,
                                         &region);
                });
  // Back to the read-only state the contract promises.
  graph.finalUse(source, frame::Use::SampledFragment);
  graph.finalUse(source, frame::Use::SampledCompute);
  graph.finalUse(destination, frame::Use::HostRead);
  graph.compile();
  context.immediateSubmit([&](VkCommandBuffer commandBuffer) { graph.execute(commandBuffer, nullptr); },
                          "ibl readback");
  buffer->invalidate();

  result.values.resize(sampleCount);
  const std::uint8_t* mapped = buffer->mapped();
  if (format.halfFloat) {
    for (std::size_t i = 0; i < sampleCount; ++i) {
      std::uint16_t bits = 0;
      std::memcpy(&bits, mapped + i * 2, 2);
      result.values[i] = glm::unpackHalf1x16(bits);
    }
  } else {
    std::memcpy(result.values.data(), mapped, bytes);
  }
  return result;
}

}  // namespace salamander::passes

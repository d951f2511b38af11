#include "passes/taa/taa_pass.h"

#include <vector>

#include "gpu/upload.h"
#include "shared/frame_types.h"
#include "shared/temporal_types.h"

namespace salamander::passes {

namespace {
constexpr VkFormat kHistoryFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
}

Result<TaaPass> TaaPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  TaaPass pass;
  pass.context_ = &context;
  auto sampler = [&](VkFilter filter, const char* name) {
    return gpu::createSampler(context, {.magFilter = filter,
                                        .minFilter = filter,
                                        .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                        .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                        .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                        .maxLod = 0.0f,
                                        .name = name});
  };
  pass.nearest_ = sampler(VK_FILTER_NEAREST, "taa nearest sampler");
  pass.linear_ = sampler(VK_FILTER_LINEAR, "taa history sampler");
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kTaaCurrentBinding, sampled, compute},
                                      {shared::kTaaHistoryBinding, sampled, compute},
                                      {shared::kTaaMotionBinding, sampled, compute},
                                      {shared::kTaaPreviousMotionBinding, sampled, compute},
                                      {shared::kTaaDepthBinding, sampled, compute},
                                      {shared::kTaaOutputBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
                                     4, "taa");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.table_.layout()},
                                           sizeof(shared::TaaPushConstants), "taa layout");
  auto pipeline = gpu::createComputePipeline(context, pass.layout_.get(), "taa.comp", "taa");
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void TaaPass::release() {
  for (gpu::Image& image : history_) image = gpu::Image();
  lastStates_ = {};
  views_ = {};
  extent_ = {};
  historyValid_ = false;
  framesSinceReset_ = 0;
}

Status TaaPass::allocate(VkExtent2D extent) {
  release();
  for (std::uint32_t index = 0; index < 2; ++index) {
    auto image = gpu::Image::create(*context_, {.format = kHistoryFormat,
                                                .extent = extent,
                                                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                         VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                .category = gpu::MemoryCategory::RenderTargets,
                                                .name = "taa history " + std::to_string(index)});
    if (!image) return image.error();
    history_[index] = std::move(image).value();
  }
  extent_ = extent;
  return success();
}

void TaaPass::writeSets(const FrameTargets& targets, const MotionVectorsPass::Targets& motion, std::uint32_t motionCurrent) {
  const std::array<VkImageView, 4> views = {targets.hdr.view, targets.depth.view, motion.current.view, motion.previous.view};
  if (views_[motionCurrent] == views) return;
  views_[motionCurrent] = views;
  const VkImageLayout read = frame::accessState(frame::Use::SampledCompute).layout;
  const VkImageLayout depthRead = frame::accessState(frame::Use::SampledDepthCompute).layout;
  for (std::uint32_t historyIndex = 0; historyIndex < 2; ++historyIndex) {
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kTaaCurrentBinding, targets.hdr.view, nearest_.get(), read),
        gpu::imageWrite(shared::kTaaHistoryBinding, history_[historyIndex ^ 1u].view(), linear_.get(), read),
        gpu::imageWrite(shared::kTaaMotionBinding, motion.current.view, nearest_.get(), read),
        gpu::imageWrite(shared::kTaaPreviousMotionBinding, motion.previous.view, nearest_.get(), read),
        gpu::imageWrite(shared::kTaaDepthBinding, targets.depth.view, nearest_.get(), depthRead),
        gpu::imageWrite(shared::kTaaOutputBinding, history_[historyIndex].view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL)};
    VkDescriptorSet& set = sets_[historyIndex][motionCurrent];
    if (set == VK_NULL_HANDLE) {
      set = table_.allocate(writes, "taa set " + std::to_string(historyIndex) + std::to_string(motionCurrent));
    } else {
      table_.update(set, writes);
    }
  }
}

Result<TargetImage> TaaPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets,
                                   const MotionVectorsPass::Targets& motion, const PassFrame& frame,
                                   const TaaParameters& parameters) {
  if (targets.extent.width != extent_.width || targets.extent.height != extent_.height) {
    SALAMANDER_TRY(allocate(targets.extent));
  }
  writeSets(targets, motion, motion.index);
  current_ ^= 1u;
  const std::uint32_t current = current_;
  const bool reset = !historyValid_ || !motion.previousValid;
  for (std::uint32_t index = 0; index < 2; ++index) {
    frame::AccessState initial = lastStates_[index];
    if (index == current) initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // fully rewritten
    handles_[index] = graph.importImage({.name = history_[index].name(), .image = history_[index].handle(),
                                         .range = history_[index].fullRange(), .initial = initial});
  }
  ran_ = true;
  // A history image never written (just allocated) is read by the resolve's descriptor set, unused: give
  // it a layout and contents once (zeros; a reset frame ignores them).
  if (lastStates_[current ^ 1u].layout == VK_IMAGE_LAYOUT_UNDEFINED) {
    graph.addPass("taa history clear", {{handles_[current ^ 1u], frame::Use::TransferDestination}}, {},
                  [image = history_[current ^ 1u].handle()](VkCommandBuffer commandBuffer) {
                    const VkClearColorValue zero{};
                    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                    vkCmdClearColorImage(commandBuffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
                  });
  }
  const shared::TaaPushConstants push{.stillWeight = parameters.stillWeight,
                                      .movingWeight = parameters.movingWeight,
                                      .velocityRejection = parameters.velocityRejectionPixels,
                                      .resetHistory = reset ? 1u : 0u,
                                      .padding0 = 0,
                                      .padding1 = 0,
                                      .padding2 = 0,
                                      .padding3 = 0};
  const VkDescriptorSet set = sets_[current][motion.index];
  graph.addPass("taa",
                {{targets.hdr.handle, frame::Use::SampledCompute},
                 {targets.depth.handle, frame::Use::SampledDepthCompute},
                 {motion.current.handle, frame::Use::SampledCompute},
                 {motion.previous.handle, frame::Use::SampledCompute},
                 {handles_[current ^ 1u], frame::Use::SampledCompute},
                 {handles_[current], frame::Use::StorageWriteCompute}},
                {}, [this, push, set, &frame, extent = targets.extent](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
                  const VkDescriptorSet sets[2] = {frame.frameSet, set};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 2, sets, 0,
                                          nullptr);
                  vkCmdPushConstants(commandBuffer, layout_.get(),
                                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT,
                                     0, sizeof(push), &push);
                  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
                });
  framesSinceReset_ = reset ? 1 : framesSinceReset_ + 1;
  historyValid_ = true;
  return TargetImage{.handle = handles_[current], .image = history_[current].handle(), .view = history_[current].view(),
                     .storageView = history_[current].view(), .format = kHistoryFormat};
}

void TaaPass::finishFrame(const frame::RenderGraph& graph) {
  if (!ran_) return;
  for (std::uint32_t index = 0; index < 2; ++index) lastStates_[index] = graph.finalState(handles_[index]);
  handles_ = {};
  ran_ = false;
}

VkDeviceSize TaaPass::bytes() const {
  VkDeviceSize total = 0;
  for (const gpu::Image& image : history_) {
    if (image) total += image.sizeInMemory();
  }
  return total;
}

}  // namespace salamander::passes

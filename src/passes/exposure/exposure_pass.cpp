#include "passes/exposure/exposure_pass.h"

#include <cmath>
#include <vector>

#include "gpu/upload.h"

namespace salamander::passes {

Result<ExposurePass> ExposurePass::create(gpu::GpuContext& context) {
  ExposurePass pass;
  pass.sampler_ = gpu::createTexelSampler(context, "exposure sampler");
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kExposureHdrBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
                                      {shared::kExposureHistogramBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute},
                                      {shared::kExposureStateBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute}},
                                     1, "exposure");
  pass.layout_ = gpu::createPipelineLayout(context, {pass.table_.layout()}, sizeof(shared::ExposurePushConstants),
                                           "exposure layout");
  auto histogram = gpu::createComputePipeline(context, pass.layout_.get(), "luminance_histogram.comp", "exposure histogram");
  if (!histogram) return histogram.error();
  pass.histogramPipeline_ = std::move(histogram).value();
  auto adapt = gpu::createComputePipeline(context, pass.layout_.get(), "exposure_adapt.comp", "exposure adapt");
  if (!adapt) return adapt.error();
  pass.adaptPipeline_ = std::move(adapt).value();
  auto histogramBuffer = gpu::Buffer::create(context, {.size = sizeof(shared::ExposureHistogram),
                                                       .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                       .category = gpu::MemoryCategory::RenderTargets,
                                                       .name = "exposure histogram"});
  if (!histogramBuffer) return histogramBuffer.error();
  pass.histogram_ = std::move(histogramBuffer).value();
  auto stateBuffer = gpu::Buffer::create(context, {.size = sizeof(shared::ExposureState),
                                                   .usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                            VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                                   .category = gpu::MemoryCategory::RenderTargets,
                                                   .name = "exposure state"});
  if (!stateBuffer) return stateBuffer.error();
  pass.state_ = std::move(stateBuffer).value();
  return pass;
}

frame::BufferHandle ExposurePass::importState(frame::RenderGraph& graph) {
  stateHandle_ = graph.importBuffer({.name = "exposure state", .buffer = state_.handle(), .size = state_.size(),
                                     .initial = stateState_});
  return stateHandle_;
}

void ExposurePass::addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent,
                         const ExposureSettings& settings) {
  if (hdr.view != hdrView_) {  // the first use or new targets (no frame in flight then)
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kExposureHdrBinding, hdr.view, sampler_.get(),
                        frame::accessState(frame::Use::SampledCompute).layout),
        gpu::bufferWrite(shared::kExposureHistogramBinding, histogram_.handle()),
        gpu::bufferWrite(shared::kExposureStateBinding, state_.handle())};
    if (set_ == VK_NULL_HANDLE) {
      set_ = table_.allocate(writes, "exposure set");
    } else {
      table_.update(set_, writes);
    }
    hdrView_ = hdr.view;
  }
  histogramHandle_ = graph.importBuffer({.name = "exposure histogram", .buffer = histogram_.handle(),
                                         .size = histogram_.size(), .initial = histogramState_});
  const float dt = std::max(settings.frameSeconds, 0.0f);
  const float tau = settings.timeConstantSeconds;
  push_ = {.width = extent.width,
           .height = extent.height,
           .adaptation = tau > 0.0f ? 1.0f - std::exp(-dt / tau) : 1.0f,
           .compensationEv = settings.compensationEv,
           .lowPercentile = kLowPercentile,
           .highPercentile = kHighPercentile,
           .middleGrey = kMiddleGrey,
           .padding0 = 0};
  if (!initialized_) {
    // The adapted luminance starts where middle grey maps to itself: the multiplier is 2^compensation.
    const shared::ExposureState initial{.multiplier = std::exp2(settings.compensationEv),
                                        .adaptedLog2Luminance = std::log2(kMiddleGrey),
                                        .targetLog2Luminance = std::log2(kMiddleGrey),
                                        .frames = 0};
    graph.addPass("exposure reset", {},
                  {{histogramHandle_, frame::Use::TransferDestination}, {stateHandle_, frame::Use::TransferDestination}},
                  [this, initial](VkCommandBuffer commandBuffer) {
                    vkCmdFillBuffer(commandBuffer, histogram_.handle(), 0, VK_WHOLE_SIZE, 0);
                    vkCmdUpdateBuffer(commandBuffer, state_.handle(), 0, sizeof(initial), &initial);
                  });
    initialized_ = true;
  }
  auto bind = [this](VkCommandBuffer commandBuffer, VkPipeline pipeline) {
    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0, nullptr);
    vkCmdPushConstants(commandBuffer, layout_.get(),
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       sizeof(push_), &push_);
  };
  graph.addPass("exposure histogram", {{hdr.handle, frame::Use::SampledCompute}},
                {{histogramHandle_, frame::Use::StorageBufferReadWriteCompute}},
                [this, bind, extent](VkCommandBuffer commandBuffer) {
                  bind(commandBuffer, histogramPipeline_.get());
                  const std::uint32_t group = shared::kExposureHistogramGroupSize * shared::kExposurePixelsPerThread;
                  vkCmdDispatch(commandBuffer, (extent.width + group - 1) / group, (extent.height + group - 1) / group, 1);
                });
  graph.addPass("exposure adapt", {},
                {{histogramHandle_, frame::Use::StorageBufferReadWriteCompute},
                 {stateHandle_, frame::Use::StorageBufferReadWriteCompute}},
                [this, bind](VkCommandBuffer commandBuffer) {
                  bind(commandBuffer, adaptPipeline_.get());
                  vkCmdDispatch(commandBuffer, 1, 1, 1);
                });
}

void ExposurePass::finishFrame(const frame::RenderGraph& graph) {
  if (histogramHandle_.valid()) histogramState_ = graph.finalState(histogramHandle_);
  if (stateHandle_.valid()) stateState_ = graph.finalState(stateHandle_);
  histogramHandle_ = {};
  stateHandle_ = {};
}

}  // namespace salamander::passes

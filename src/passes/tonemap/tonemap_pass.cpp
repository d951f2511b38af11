#include "passes/tonemap/tonemap_pass.h"

#include <algorithm>
#include <string>

#include "gpu/upload.h"
#include "passes/common/recording.h"

namespace salamander::passes {

Result<TonemapPass> TonemapPass::create(gpu::GpuContext& context, const SharedLayouts& layouts, VkFormat outputFormat,
                                        std::uint32_t framesInFlight, VkBuffer exposureState) {
  TonemapPass pass;
  pass.exposureState_ = exposureState;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_NEAREST,
                                               .minFilter = VK_FILTER_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .maxLod = 0.0f,
                                               .name = "tonemap sampler"});
  pass.table_ = gpu::DescriptorTable(context,
                                     {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                                      {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
                                     1, "tonemap input");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.table_.layout()}, 0, "tonemap layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "tonemap",
                                                        .vertexShader = "fullscreen.vert",
                                                        .fragmentShader = "tonemap.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {outputFormat}});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();

  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.computeTable_ = gpu::DescriptorTable(context,
                                            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
                                             {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                             {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute}},
                                            framesInFlight, "tonemap compute");
  pass.computeLayout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.computeTable_.layout()}, 0,
                                                  "tonemap compute layout");
  // Constant 0: the output is sRGB, written through its UNORM view, so the shader encodes.
  const std::uint32_t encodeSrgb = outputFormat == VK_FORMAT_R8G8B8A8_SRGB ? 1u : 0u;
  auto computePipeline = gpu::createComputePipeline(context, pass.computeLayout_.get(), "tonemap.comp",
                                                    "tonemap (compute)", {encodeSrgb});
  if (!computePipeline) return computePipeline.error();
  pass.computePipeline_ = std::move(computePipeline).value();
  pass.computeSets_.assign(framesInFlight, VK_NULL_HANDLE);
  pass.computeSetOutputs_.assign(framesInFlight, VK_NULL_HANDLE);
  return pass;
}

void TonemapPass::bindTargets(const FrameTargets& targets) {
  hdrView_ = targets.hdr.view;
  std::fill(computeSetOutputs_.begin(), computeSetOutputs_.end(), VK_NULL_HANDLE);  // rewritten on next use
  const std::vector<gpu::DescriptorWrite> writes = {
      gpu::imageWrite(0, targets.hdr.view, sampler_.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::bufferWrite(1, exposureState_)};
  if (set_ == VK_NULL_HANDLE) {
    set_ = table_.allocate(writes, "tonemap input set");
  } else {
    table_.update(set_, writes);
  }
}

void TonemapPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
                        bool preferCompute, frame::BufferHandle exposure) {
  const bool compute = preferCompute && targets.output.storageView != VK_NULL_HANDLE && frame.slot < computeSets_.size();
  std::vector<frame::BufferUse> buffers;
  if (exposure.valid()) {
    buffers.push_back({exposure, compute ? frame::Use::StorageBufferReadCompute : frame::Use::StorageBufferReadGraphics});
  }
  if (compute) {
    const VkImageView output = targets.output.storageView;
    if (computeSetOutputs_[frame.slot] != output) {
      const std::vector<gpu::DescriptorWrite> writes = {
          gpu::imageWrite(0, hdrView_, sampler_.get(), frame::accessState(frame::Use::SampledCompute).layout),
          gpu::imageWrite(1, output, VK_NULL_HANDLE, frame::accessState(frame::Use::StorageWriteCompute).layout),
          gpu::bufferWrite(2, exposureState_)};
      if (computeSets_[frame.slot] == VK_NULL_HANDLE) {
        computeSets_[frame.slot] = computeTable_.allocate(writes, "tonemap compute set " + std::to_string(frame.slot));
      } else {
        computeTable_.update(computeSets_[frame.slot], writes);
      }
      computeSetOutputs_[frame.slot] = output;
    }
    const VkDescriptorSet set = computeSets_[frame.slot];
    graph.addPass("tonemap",
                  {{targets.hdr.handle, frame::Use::SampledCompute},
                   {targets.output.handle, frame::Use::StorageWriteCompute}},
                  buffers, [this, &targets, &frame, set](VkCommandBuffer commandBuffer) {
                    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computePipeline_.get());
                    const VkDescriptorSet sets[2] = {frame.frameSet, set};
                    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, computeLayout_.get(), 0, 2,
                                            sets, 0, nullptr);
                    vkCmdDispatch(commandBuffer, (targets.extent.width + 7) / 8, (targets.extent.height + 7) / 8, 1);
                  });
    return;
  }
  graph.addPass("tonemap",
                {{targets.hdr.handle, frame::Use::SampledFragment},
                 {targets.output.handle, frame::Use::ColorAttachmentWrite}},
                buffers, [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {{.view = targets.output.view, .discardPrevious = true}},
                                 std::nullopt);
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
                  const VkDescriptorSet sets[2] = {frame.frameSet, set_};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 2, sets, 0,
                                          nullptr);
                  vkCmdDraw(commandBuffer, 3, 1, 0, 0);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

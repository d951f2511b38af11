#include "passes/tonemap/tonemap_pass.h"

#include "gpu/upload.h"
#include "passes/common/recording.h"

namespace salamander::passes {

Result<TonemapPass> TonemapPass::create(gpu::GpuContext& context, const SharedLayouts& layouts, VkFormat outputFormat) {
  TonemapPass pass;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_NEAREST,
                                               .minFilter = VK_FILTER_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .maxLod = 0.0f,
                                               .name = "tonemap sampler"});
  pass.table_ = gpu::DescriptorTable(context, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
                                     1, "tonemap input");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.table_.layout()}, 0, "tonemap layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "tonemap",
                                                        .vertexShader = "fullscreen.vert",
                                                        .fragmentShader = "tonemap.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {outputFormat}});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void TonemapPass::bindTargets(const FrameTargets& targets) {
  const std::vector<gpu::DescriptorWrite> writes = {
      gpu::imageWrite(0, targets.hdr.view, sampler_.get(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)};
  if (set_ == VK_NULL_HANDLE) {
    set_ = table_.allocate(writes, "tonemap input set");
  } else {
    table_.update(set_, writes);
  }
}

void TonemapPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  graph.addPass("tonemap",
                {{targets.hdr.handle, frame::Use::SampledFragment},
                 {targets.output.handle, frame::Use::ColorAttachmentWrite}},
                {}, [this, &targets, &frame](VkCommandBuffer commandBuffer) {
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

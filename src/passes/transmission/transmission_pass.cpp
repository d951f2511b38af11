#include "passes/transmission/transmission_pass.h"

#include <vector>

#include "gpu/upload.h"
#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"
#include "shared/transmission_types.h"

namespace salamander::passes {

Result<TransmissionPass> TransmissionPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  TransmissionPass pass;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_LINEAR,
                                               .minFilter = VK_FILTER_LINEAR,
                                               .mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .name = "scene copy sampler"});
  pass.table_ = gpu::DescriptorTable(
      context, {{shared::kSceneCopyBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
      1, "transmission scene copy");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, layouts.environment,
                                                     layouts.extensions, pass.table_.layout()},
                                           sizeof(shared::DrawPushConstants), "transmission layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "transmission",
                                                        .vertexShader = "scene.vert",
                                                        .fragmentShader = "transmission.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT},
                                                        .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                        .depthTest = true,
                                                        .depthWrite = true,
                                                        .depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL,
                                                        .specialization = materialSpecialization(context)});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void TransmissionPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
                             const SceneCopy& copy) {
  if (frame.transmissionDraws.empty()) return;
  const VkImageLayout sampled = frame::accessState(frame::Use::SampledFragment).layout;
  if (copy.generation != boundGeneration_) {
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kSceneCopyBinding, copy.view, sampler_.get(), sampled)};
    if (set_ == VK_NULL_HANDLE) {
      set_ = table_.allocate(writes, "transmission scene copy set");
    } else {
      table_.update(set_, writes);
    }
    boundGeneration_ = copy.generation;
  }
  std::vector<frame::ImageUse> images = {{targets.depth.handle, frame::Use::DepthAttachmentWrite},
                                         {targets.shadowMap.handle, frame::Use::SampledDepthFragment},
                                         {targets.hdr.handle, frame::Use::ColorAttachmentReadWrite}};
  for (const frame::ImageHandle level : copy.levels) images.push_back({level, frame::Use::SampledFragment});
  graph.addPass("transmission", std::move(images), vertexReads(frame, frame::Use::StorageBufferReadGraphics),
                [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {{.view = targets.hdr.view}},
                                 DepthAttachment{.view = targets.depth.view, .readOnly = false});
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1,
                                          &frame.frameSet, 0, nullptr);
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 2, 1,
                                          &frame.environmentSet, 0, nullptr);
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(),
                                          shared::kSceneCopySet, 1, &set_, 0, nullptr);
                  drawScene(commandBuffer, layout_.get(), *frame.scene, frame.transmissionDraws,
                            MaterialBinding::TexturesAndExtensions);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

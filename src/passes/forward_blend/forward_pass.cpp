#include "passes/forward_blend/forward_pass.h"

#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"

namespace salamander::passes {

Result<ForwardBlendPass> ForwardBlendPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  ForwardBlendPass pass;
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, layouts.environment},
                                           sizeof(shared::DrawPushConstants), "forward blend layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "forward blend",
                                                        .vertexShader = "scene.vert",
                                                        .fragmentShader = "forward.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT},
                                                        .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                        .depthTest = true,
                                                        .depthWrite = false,
                                                        .depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL,
                                                        .alphaBlend = true,
                                                        .specialization = materialSpecialization(context)});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void ForwardBlendPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  if (frame.blendDraws.empty()) return;
  graph.addPass("forward blend",
                {{targets.depth.handle, frame::Use::DepthAttachmentRead},
                 {targets.shadowMap.handle, frame::Use::SampledDepthFragment},
                 {targets.hdr.handle, frame::Use::ColorAttachmentReadWrite}},
                vertexReads(frame, frame::Use::StorageBufferReadGraphics),
                [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {{.view = targets.hdr.view}},
                                 DepthAttachment{.view = targets.depth.view, .readOnly = true});
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1,
                                          &frame.frameSet, 0, nullptr);
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 2, 1,
                                          &frame.environmentSet, 0, nullptr);
                  drawScene(commandBuffer, layout_.get(), *frame.scene, frame.blendDraws, MaterialBinding::Textures);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

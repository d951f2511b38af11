#include "passes/forward_blend/forward_pass.h"

#include <span>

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
  pass.layeredLayout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, layouts.environment,
                                                            layouts.extensions},
                                                  sizeof(shared::DrawPushConstants), "forward blend layered layout");
  auto layered = gpu::createGraphicsPipeline(context, {.name = "forward blend layered",
                                                       .vertexShader = "scene.vert",
                                                       .fragmentShader = "forward_layered.frag",
                                                       .layout = pass.layeredLayout_.get(),
                                                       .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT},
                                                       .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                       .depthTest = true,
                                                       .depthWrite = false,
                                                       .depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL,
                                                       .alphaBlend = true,
                                                       .specialization = materialSpecialization(context)});
  if (!layered) return layered.error();
  pass.layeredPipeline_ = std::move(layered).value();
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
                  // Runs of consecutive draws of one kind, in the back-to-front order, each with its pipeline.
                  const std::span<const upload::GpuDraw* const> draws = frame.blendDraws;
                  for (std::size_t first = 0; first < draws.size();) {
                    const bool layered = draws[first]->shadingExtensions;
                    std::size_t end = first + 1;
                    while (end < draws.size() && draws[end]->shadingExtensions == layered) ++end;
                    VkPipelineLayout layout = layered ? layeredLayout_.get() : layout_.get();
                    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                                      layered ? layeredPipeline_.get() : pipeline_.get());
                    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1,
                                            &frame.frameSet, 0, nullptr);
                    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 2, 1,
                                            &frame.environmentSet, 0, nullptr);
                    drawScene(commandBuffer, layout, *frame.scene, draws.subspan(first, end - first),
                              layered ? MaterialBinding::TexturesAndExtensions : MaterialBinding::Textures);
                    first = end;
                  }
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

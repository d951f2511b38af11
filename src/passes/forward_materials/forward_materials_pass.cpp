#include "passes/forward_materials/forward_materials_pass.h"

#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"

namespace salamander::passes {

Result<ForwardMaterialsPass> ForwardMaterialsPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  ForwardMaterialsPass pass;
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, layouts.environment,
                                                     layouts.extensions},
                                           sizeof(shared::DrawPushConstants), "forward materials layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "forward materials",
                                                        .vertexShader = "scene.vert",
                                                        .fragmentShader = "forward_materials.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT},
                                                        .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                        .depthTest = true,
                                                        .depthWrite = false,
                                                        .depthCompare = VK_COMPARE_OP_EQUAL,
                                                        .specialization = materialSpecialization(context)});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void ForwardMaterialsPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets,
                                 const PassFrame& frame) const {
  if (frame.extensionDraws.empty()) return;
  const std::uint32_t view = frame.uniforms->debugView;
  // The final image and the extension views (kViewClearcoat .. kViewSheenRoughness) only.
  if (view != shared::kViewFinal && (view < shared::kViewClearcoat || view > shared::kViewSheenRoughness)) return;
  graph.addPass("forward materials",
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
                  drawScene(commandBuffer, layout_.get(), *frame.scene, frame.extensionDraws,
                            MaterialBinding::TexturesAndExtensions);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

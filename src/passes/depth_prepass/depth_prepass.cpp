#include "passes/depth_prepass/depth_prepass.h"

#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"

namespace salamander::passes {

Result<DepthPrepass> DepthPrepass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  DepthPrepass pass;
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material}, sizeof(shared::DrawPushConstants),
                                           "depth prepass layout");
  gpu::GraphicsPipelineDescription description{
      .name = "depth prepass (opaque)",
      .vertexShader = "scene.vert",
      .layout = pass.layout_.get(),
      .depthFormat = VK_FORMAT_D32_SFLOAT,
      .depthTest = true,
      .depthWrite = true,
      .depthCompare = VK_COMPARE_OP_GREATER,
  };
  auto opaque = gpu::createGraphicsPipeline(context, description);
  if (!opaque) return opaque.error();
  pass.opaquePipeline_ = std::move(opaque).value();
  description.name = "depth prepass (alpha mask)";
  description.fragmentShader = "depth_mask.frag";
  description.specialization = materialSpecialization(context);
  auto mask = gpu::createGraphicsPipeline(context, description);
  if (!mask) return mask.error();
  pass.maskPipeline_ = std::move(mask).value();
  return pass;
}

void DepthPrepass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  graph.addPass("depth prepass", {{targets.depth.handle, frame::Use::DepthAttachmentWrite}},
                vertexReads(frame, frame::Use::StorageBufferReadGraphics),
                [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {}, DepthAttachment{.view = targets.depth.view, .clear = 0.0f});
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), shared::kFrameSet,
                                          1, &frame.frameSet, 0, nullptr);
                  std::vector<const upload::GpuDraw*> opaque;
                  std::vector<const upload::GpuDraw*> masked;
                  for (const upload::GpuDraw* draw : frame.opaqueDraws) {
                    (draw->alphaMode == scene::AlphaMode::Mask ? masked : opaque).push_back(draw);
                  }
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, opaquePipeline_.get());
                  drawScene(commandBuffer, layout_.get(), *frame.scene, opaque, MaterialBinding::None);
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, maskPipeline_.get());
                  drawScene(commandBuffer, layout_.get(), *frame.scene, masked, MaterialBinding::Textures);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

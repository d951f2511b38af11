#include "passes/shadow/shadow_pass.h"

#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"

namespace salamander::passes {

Result<ShadowPass> ShadowPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  ShadowPass pass;
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material}, sizeof(shared::DrawPushConstants),
                                           "shadow layout");
  gpu::GraphicsPipelineDescription description{
      .name = "shadow (opaque)",
      .vertexShader = "shadow.vert",
      .layout = pass.layout_.get(),
      .depthFormat = VK_FORMAT_D32_SFLOAT,
      .depthTest = true,
      .depthWrite = true,
      .depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL,
      .depthBias = true,
      .depthClamp = true,
  };
  auto opaque = gpu::createGraphicsPipeline(context, description);
  if (!opaque) return opaque.error();
  pass.opaquePipeline_ = std::move(opaque).value();
  description.name = "shadow (alpha mask)";
  description.fragmentShader = "depth_mask.frag";
  description.specialization = materialSpecialization(context);
  auto mask = gpu::createGraphicsPipeline(context, description);
  if (!mask) return mask.error();
  pass.maskPipeline_ = std::move(mask).value();
  return pass;
}

void ShadowPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame, bool enabled) const {
  std::vector<frame::ImageUse> uses;
  if (frame.cascadesToRender != 0) uses.push_back({targets.shadowMap.handle, frame::Use::DepthAttachmentWrite});
  graph.addPass("shadow cascades", uses, vertexReads(frame, frame::Use::StorageBufferReadGraphics),
                [this, &targets, &frame, enabled](VkCommandBuffer commandBuffer) {
                  for (std::uint32_t cascade = 0; cascade < targets.shadowCascadeViews.size(); ++cascade) {
                    if ((frame.cascadesToRender & (1u << cascade)) == 0) continue;
                    beginRendering(commandBuffer, targets.shadowExtent, {},
                                   DepthAttachment{.view = targets.shadowCascadeViews[cascade], .clear = 1.0f});
                    if (enabled && cascade < frame.cascadeDraws.size()) {
                      // Slope-scaled bias in the rasterizer; the lighting pass adds a normal offset.
                      vkCmdSetDepthBias(commandBuffer, 1.0f, 0.0f, 1.5f);
                      vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(),
                                              shared::kFrameSet, 1, &frame.frameSet, 0, nullptr);
                      std::vector<const upload::GpuDraw*> opaque;
                      std::vector<const upload::GpuDraw*> masked;
                      for (const upload::GpuDraw* draw : frame.cascadeDraws[cascade]) {
                        (draw->alphaMode == scene::AlphaMode::Opaque ? opaque : masked).push_back(draw);
                      }
                      vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, opaquePipeline_.get());
                      drawScene(commandBuffer, layout_.get(), *frame.scene, opaque, MaterialBinding::None, cascade);
                      vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, maskPipeline_.get());
                      drawScene(commandBuffer, layout_.get(), *frame.scene, masked, MaterialBinding::Textures, cascade);
                    }
                    endRendering(commandBuffer);
                  }
                });
}

}  // namespace salamander::passes

#include "passes/skybox/skybox_pass.h"

#include "passes/common/recording.h"

namespace salamander::passes {

Result<SkyboxPass> SkyboxPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  SkyboxPass pass;
  // Set 1 is unused by the skybox but the layout keeps set numbers the same as the lighting pass.
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material, layouts.environment}, 0,
                                           "skybox layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "skybox",
                                                        .vertexShader = "fullscreen.vert",
                                                        .fragmentShader = "skybox.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT},
                                                        .depthFormat = VK_FORMAT_D32_SFLOAT,
                                                        .depthTest = true,
                                                        .depthWrite = false,
                                                        .depthCompare = VK_COMPARE_OP_EQUAL});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void SkyboxPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  graph.addPass("skybox",
                {{targets.depth.handle, frame::Use::DepthAttachmentRead},
                 {targets.shadowMap.handle, frame::Use::SampledDepthFragment},
                 {targets.hdr.handle, frame::Use::ColorAttachmentReadWrite}},
                {}, [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {{.view = targets.hdr.view}},
                                 DepthAttachment{.view = targets.depth.view, .readOnly = true});
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1,
                                          &frame.frameSet, 0, nullptr);
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 2, 1,
                                          &frame.environmentSet, 0, nullptr);
                  vkCmdDraw(commandBuffer, 3, 1, 0, 0);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

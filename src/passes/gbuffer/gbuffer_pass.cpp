#include "passes/gbuffer/gbuffer_pass.h"

#include "passes/common/material_pipeline.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"
#include "shared/frame_types.h"

namespace salamander::passes {

Result<GBufferPass> GBufferPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  GBufferPass pass;
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, layouts.material}, sizeof(shared::DrawPushConstants),
                                           "gbuffer layout");
  auto pipelineFor = [&](const char* name, const char* fragmentShader) {
    return gpu::createGraphicsPipeline(
        context, {.name = name,
                  .vertexShader = "scene.vert",
                  .fragmentShader = fragmentShader,
                  .layout = pass.layout_.get(),
                  .colorFormats = {VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8_UNORM,
                                   VK_FORMAT_B10G11R11_UFLOAT_PACK32},
                  .depthFormat = VK_FORMAT_D32_SFLOAT,
                  .depthTest = true,
                  .depthWrite = false,
                  .depthCompare = VK_COMPARE_OP_EQUAL,
                  .specialization = materialSpecialization(context)});
  };
  auto pipeline = pipelineFor("gbuffer", "gbuffer.frag");
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  if (context.capabilities().fragmentPrimitiveId) {
    auto meshlets = pipelineFor("gbuffer meshlets", "gbuffer_meshlets.frag");
    if (!meshlets) return meshlets.error();
    pass.meshletPipeline_ = std::move(meshlets).value();
  }
  return pass;
}

void GBufferPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  graph.addPass("gbuffer",
                {{targets.depth.handle, frame::Use::DepthAttachmentRead},
                 {targets.albedo.handle, frame::Use::ColorAttachmentWrite},
                 {targets.normal.handle, frame::Use::ColorAttachmentWrite},
                 {targets.parameters.handle, frame::Use::ColorAttachmentWrite},
                 {targets.emissive.handle, frame::Use::ColorAttachmentWrite}},
                vertexReads(frame, frame::Use::StorageBufferReadGraphics),
                [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  const VkClearColorValue black{};
                  beginRendering(commandBuffer, targets.extent,
                                 {{targets.albedo.view, black}, {targets.normal.view, black},
                                  {targets.parameters.view, black}, {targets.emissive.view, black}},
                                 DepthAttachment{.view = targets.depth.view, .readOnly = true});
                  const bool meshlets = frame.uniforms->debugView == shared::kViewMeshlets && meshletPipeline_;
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS,
                                    meshlets ? meshletPipeline_.get() : pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), shared::kFrameSet,
                                          1, &frame.frameSet, 0, nullptr);
                  drawScene(commandBuffer, layout_.get(), *frame.scene, frame.opaqueDraws, MaterialBinding::Textures);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

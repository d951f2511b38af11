#include "passes/lighting/lighting_pass.h"

#include "gpu/upload.h"
#include "passes/common/recording.h"
#include "shared/bindings.h"

namespace salamander::passes {

namespace {
std::vector<gpu::BindingSlot> gbufferSlots() {
  const VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  return {{shared::kGBufferAlbedoBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
          {shared::kGBufferNormalBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
          {shared::kGBufferParametersBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
          {shared::kGBufferEmissiveBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
          {shared::kDepthBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages},
          {shared::kAmbientOcclusionBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages}};
}
}  // namespace

Result<LightingPass> LightingPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  LightingPass pass;
  pass.sampler_ = gpu::createTexelSampler(context, "gbuffer sampler");
  pass.gbufferTable_ = gpu::DescriptorTable(context, gbufferSlots(), 1, "lighting gbuffer");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.gbufferTable_.layout(), layouts.environment}, 0,
                                           "lighting layout");
  auto pipeline = gpu::createGraphicsPipeline(context, {.name = "lighting (fragment)",
                                                        .vertexShader = "fullscreen.vert",
                                                        .fragmentShader = "lighting.frag",
                                                        .layout = pass.layout_.get(),
                                                        .colorFormats = {VK_FORMAT_R16G16B16A16_SFLOAT}});
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  auto compute = ComputeLighting::create(context, layouts);
  if (!compute) return compute.error();
  pass.compute_ = std::move(compute).value();
  return pass;
}

void LightingPass::bindTargets(const FrameTargets& targets) {
  const VkSampler sampler = sampler_.get();
  const std::vector<gpu::DescriptorWrite> writes = {
      gpu::imageWrite(shared::kGBufferAlbedoBinding, targets.albedo.view, sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kGBufferNormalBinding, targets.normal.view, sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kGBufferParametersBinding, targets.parameters.view, sampler,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kGBufferEmissiveBinding, targets.emissive.view, sampler,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kDepthBinding, targets.depth.view, sampler, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL),
      gpu::imageWrite(shared::kAmbientOcclusionBinding, targets.ambientOcclusion.view, sampler,
                      VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL),
  };
  if (gbufferSet_ == VK_NULL_HANDLE) {
    gbufferSet_ = gbufferTable_.allocate(writes, "lighting gbuffer set");
  } else {
    gbufferTable_.update(gbufferSet_, writes);
  }
  compute_.bindTargets(targets, sampler);
}

void LightingPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
                         Path path) const {
  if (path == Path::Compute) {
    compute_.addTo(graph, targets, frame);
    return;
  }
  graph.addPass("lighting",
                {{targets.albedo.handle, frame::Use::SampledFragment},
                 {targets.normal.handle, frame::Use::SampledFragment},
                 {targets.parameters.handle, frame::Use::SampledFragment},
                 {targets.emissive.handle, frame::Use::SampledFragment},
                 {targets.depth.handle, frame::Use::SampledDepthFragment},
                 {targets.shadowMap.handle, frame::Use::SampledDepthFragment},
                 {targets.ambientOcclusion.handle, frame::Use::SampledFragment},  // read with kFlagAmbientOcclusion
                 {targets.hdr.handle, frame::Use::ColorAttachmentWrite}},
                {}, [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  beginRendering(commandBuffer, targets.extent, {{.view = targets.hdr.view, .discardPrevious = true}},
                                 std::nullopt);
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
                  const VkDescriptorSet sets[3] = {frame.frameSet, gbufferSet_, frame.environmentSet};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 3, sets, 0,
                                          nullptr);
                  vkCmdDraw(commandBuffer, 3, 1, 0, 0);
                  endRendering(commandBuffer);
                });
}

}  // namespace salamander::passes

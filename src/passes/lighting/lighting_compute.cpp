#include "passes/lighting/lighting_compute.h"

#include "shared/bindings.h"
#include "shared/lighting_types.h"

namespace salamander::passes {

Result<ComputeLighting> ComputeLighting::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  ComputeLighting lighting;
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  lighting.gbufferTable_ = gpu::DescriptorTable(
      context,
      {{shared::kGBufferAlbedoBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kGBufferNormalBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kGBufferParametersBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kGBufferEmissiveBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kDepthBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kHdrOutputBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
       {shared::kAmbientOcclusionBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute}},
      1, "lighting compute gbuffer");
  lighting.layout_ = gpu::createPipelineLayout(
      context, {layouts.frame, lighting.gbufferTable_.layout(), layouts.environment}, 0, "lighting compute layout");
  auto pipeline = gpu::createComputePipeline(context, lighting.layout_.get(), "lighting.comp", "lighting (compute, tiled)");
  if (!pipeline) return pipeline.error();
  lighting.pipeline_ = std::move(pipeline).value();
  return lighting;
}

void ComputeLighting::bindTargets(const FrameTargets& targets, VkSampler gbufferSampler) {
  const VkImageLayout sampled = frame::accessState(frame::Use::SampledCompute).layout;
  const std::vector<gpu::DescriptorWrite> writes = {
      gpu::imageWrite(shared::kGBufferAlbedoBinding, targets.albedo.view, gbufferSampler, sampled),
      gpu::imageWrite(shared::kGBufferNormalBinding, targets.normal.view, gbufferSampler, sampled),
      gpu::imageWrite(shared::kGBufferParametersBinding, targets.parameters.view, gbufferSampler, sampled),
      gpu::imageWrite(shared::kGBufferEmissiveBinding, targets.emissive.view, gbufferSampler, sampled),
      gpu::imageWrite(shared::kDepthBinding, targets.depth.view, gbufferSampler,
                      frame::accessState(frame::Use::SampledDepthCompute).layout),
      gpu::imageWrite(shared::kHdrOutputBinding, targets.hdr.view, VK_NULL_HANDLE,
                      frame::accessState(frame::Use::StorageWriteCompute).layout),
      gpu::imageWrite(shared::kAmbientOcclusionBinding, targets.ambientOcclusion.view, gbufferSampler, sampled),
  };
  if (gbufferSet_ == VK_NULL_HANDLE) {
    gbufferSet_ = gbufferTable_.allocate(writes, "lighting compute gbuffer set");
  } else {
    gbufferTable_.update(gbufferSet_, writes);
  }
}

void ComputeLighting::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame) const {
  // The environment set (set 2) holds the shadow map, so it is a compute read too.
  graph.addPass("lighting",
                {{targets.albedo.handle, frame::Use::SampledCompute},
                 {targets.normal.handle, frame::Use::SampledCompute},
                 {targets.parameters.handle, frame::Use::SampledCompute},
                 {targets.emissive.handle, frame::Use::SampledCompute},
                 {targets.depth.handle, frame::Use::SampledDepthCompute},
                 {targets.shadowMap.handle, frame::Use::SampledDepthCompute},
                 {targets.ambientOcclusion.handle, frame::Use::SampledCompute},  // read with kFlagAmbientOcclusion
                 {targets.hdr.handle, frame::Use::StorageWriteCompute}},
                {}, [this, &targets, &frame](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
                  const VkDescriptorSet sets[3] = {frame.frameSet, gbufferSet_, frame.environmentSet};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 3, sets, 0,
                                          nullptr);
                  const std::uint32_t tile = shared::kLightTileSize;
                  vkCmdDispatch(commandBuffer, (targets.extent.width + tile - 1) / tile,
                                (targets.extent.height + tile - 1) / tile, 1);
                });
}

}  // namespace salamander::passes

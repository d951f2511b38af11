#include "passes/fxaa/fxaa_pass.h"

#include "gpu/upload.h"
#include "shared/antialiasing_types.h"

namespace salamander::passes {

Result<FxaaPass> FxaaPass::create(gpu::GpuContext& context, const SharedLayouts& layouts, VkBuffer exposureState) {
  FxaaPass pass;
  pass.context_ = &context;
  pass.exposureState_ = exposureState;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_LINEAR,
                                               .minFilter = VK_FILTER_LINEAR,
                                               .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .maxLod = 0.0f,
                                               .name = "fxaa sampler"});
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kFxaaSourceBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
                                      {shared::kFxaaTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                      {shared::kFxaaExposureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, compute}},
                                     1, "fxaa");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.table_.layout()},
                                           sizeof(shared::FxaaPushConstants), "fxaa layout");
  auto pipeline = gpu::createComputePipeline(context, pass.layout_.get(), "fxaa.comp", "fxaa");
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void FxaaPass::release() {
  output_ = gpu::Image();
  extent_ = {};
  hdrView_ = VK_NULL_HANDLE;
  lastState_ = {};
}

Result<TargetImage> FxaaPass::addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent,
                                    const PassFrame& frame, frame::BufferHandle exposure) {
  if (extent.width != extent_.width || extent.height != extent_.height || hdr.view != hdrView_) {
    // The first frame with FXAA or one after a resize (no frame in flight): (re)allocate and rewrite.
    release();
    auto image = gpu::Image::create(*context_, {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                                .extent = extent,
                                                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT,
                                                .category = gpu::MemoryCategory::RenderTargets,
                                                .name = "fxaa output"});
    if (!image) return image.error();
    output_ = std::move(image).value();
    extent_ = extent;
    hdrView_ = hdr.view;
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kFxaaSourceBinding, hdr.view, sampler_.get(),
                        frame::accessState(frame::Use::SampledCompute).layout),
        gpu::imageWrite(shared::kFxaaTargetBinding, output_.view(), VK_NULL_HANDLE,
                        frame::accessState(frame::Use::StorageWriteCompute).layout),
        gpu::bufferWrite(shared::kFxaaExposureBinding, exposureState_)};
    if (set_ == VK_NULL_HANDLE) {
      set_ = table_.allocate(writes, "fxaa set");
    } else {
      table_.update(set_, writes);
    }
  }
  frame::AccessState initial = lastState_;
  initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // fully rewritten every frame
  handle_ = graph.importImage({.name = output_.name(), .image = output_.handle(), .range = output_.fullRange(), .initial = initial});
  const shared::FxaaPushConstants push{
      .texelSize = {1.0f / static_cast<float>(extent.width), 1.0f / static_cast<float>(extent.height)},
      .subpixel = 0.75f,
      .edgeThreshold = 0.166f,
      .edgeThresholdMinimum = 0.0833f,
      .padding0 = 0,
      .padding1 = 0,
      .padding2 = 0};
  std::vector<frame::BufferUse> buffers;
  if (exposure.valid()) buffers.push_back({exposure, frame::Use::StorageBufferReadCompute});
  graph.addPass("fxaa", {{hdr.handle, frame::Use::SampledCompute}, {handle_, frame::Use::StorageWriteCompute}}, buffers,
                [this, push, extent, &frame](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
                  const VkDescriptorSet sets[2] = {frame.frameSet, set_};
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 2, sets, 0,
                                          nullptr);
                  vkCmdPushConstants(commandBuffer, layout_.get(),
                                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT,
                                     0, sizeof(push), &push);
                  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
                });
  return TargetImage{.handle = handle_, .image = output_.handle(), .view = output_.view(), .storageView = output_.view(),
                     .format = VK_FORMAT_R16G16B16A16_SFLOAT};
}

void FxaaPass::finishFrame(const frame::RenderGraph& graph) {
  if (handle_.valid()) lastState_ = graph.finalState(handle_);
  handle_ = {};
}

}  // namespace salamander::passes

#include "passes/accumulate/accumulate_pass.h"

#include "shared/antialiasing_types.h"

namespace salamander::passes {

Result<AccumulatePass> AccumulatePass::create(gpu::GpuContext& context) {
  AccumulatePass pass;
  pass.context_ = &context;
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kAccumulateHdrBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute},
                                      {shared::kAccumulateSumBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
                                     1, "accumulate");
  pass.layout_ = gpu::createPipelineLayout(context, {pass.table_.layout()}, sizeof(shared::AccumulatePushConstants),
                                           "accumulate layout");
  auto pipeline = gpu::createComputePipeline(context, pass.layout_.get(), "accumulate.comp", "accumulate");
  if (!pipeline) return pipeline.error();
  pass.pipeline_ = std::move(pipeline).value();
  return pass;
}

void AccumulatePass::release() {
  sum_ = gpu::Image();
  extent_ = {};
  hdrView_ = VK_NULL_HANDLE;
  lastState_ = {};
}

Status AccumulatePass::addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent,
                             std::uint32_t frameIndex) {
  const VkImageLayout storage = frame::accessState(frame::Use::StorageReadWriteCompute).layout;
  if (extent.width != extent_.width || extent.height != extent_.height || hdr.view != hdrView_) {
    // The first accumulating frame or one after a resize (no frame in flight): (re)allocate and rewrite.
    release();
    auto image = gpu::Image::create(*context_, {.format = VK_FORMAT_R32G32B32A32_SFLOAT,
                                                .extent = extent,
                                                .usage = VK_IMAGE_USAGE_STORAGE_BIT,
                                                .category = gpu::MemoryCategory::RenderTargets,
                                                .name = "accumulation"});
    if (!image) return image.error();
    sum_ = std::move(image).value();
    extent_ = extent;
    hdrView_ = hdr.view;
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kAccumulateHdrBinding, hdr.view, VK_NULL_HANDLE, storage),
        gpu::imageWrite(shared::kAccumulateSumBinding, sum_.view(), VK_NULL_HANDLE, storage)};
    if (set_ == VK_NULL_HANDLE) {
      set_ = table_.allocate(writes, "accumulate set");
    } else {
      table_.update(set_, writes);
    }
  }
  frame::AccessState initial = lastState_;
  // Frame 0 overwrites the sum; later frames read what the previous frame left.
  if (frameIndex == 0) initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;
  handle_ = graph.importImage({.name = sum_.name(), .image = sum_.handle(), .range = sum_.fullRange(), .initial = initial});
  const shared::AccumulatePushConstants push{.frameIndex = frameIndex,
                                             .weight = 1.0f / static_cast<float>(frameIndex + 1),
                                             .padding0 = 0,
                                             .padding1 = 0};
  graph.addPass("accumulate",
                {{hdr.handle, frame::Use::StorageReadWriteCompute}, {handle_, frame::Use::StorageReadWriteCompute}}, {},
                [this, push, extent](VkCommandBuffer commandBuffer) {
                  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
                  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set_, 0,
                                          nullptr);
                  vkCmdPushConstants(commandBuffer, layout_.get(),
                                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT,
                                     0, sizeof(push), &push);
                  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
                });
  return success();
}

void AccumulatePass::finishFrame(const frame::RenderGraph& graph) {
  if (handle_.valid()) lastState_ = graph.finalState(handle_);
  handle_ = {};
}

}  // namespace salamander::passes

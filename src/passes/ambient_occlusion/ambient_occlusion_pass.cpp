#include "passes/ambient_occlusion/ambient_occlusion_pass.h"

#include <vector>

#include "gpu/upload.h"

namespace salamander::passes {

namespace {

bool storageAndSampled(gpu::GpuContext& context, VkFormat format) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  return (properties.optimalTilingFeatures & needed) == needed;
}

}  // namespace

bool AmbientOcclusionPass::supported(gpu::GpuContext& context) {
  return storageAndSampled(context, kFormat) && storageAndSampled(context, kRawFormat);
}

Result<AmbientOcclusionPass> AmbientOcclusionPass::create(gpu::GpuContext& context, const SharedLayouts& layouts) {
  if (!supported(context)) return makeError("the device cannot write R8_UNORM or R16G16_SFLOAT storage images");
  AmbientOcclusionPass pass;
  pass.context_ = &context;
  pass.sampler_ = gpu::createTexelSampler(context, "ambient occlusion sampler");
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(
      context,
      {{shared::kAmbientOcclusionDepthBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kAmbientOcclusionNormalBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kAmbientOcclusionSourceBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kAmbientOcclusionTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
      2, "ambient occlusion");
  pass.layout_ = gpu::createPipelineLayout(context, {layouts.frame, pass.table_.layout()},
                                           sizeof(shared::AmbientOcclusionPushConstants), "ambient occlusion layout");
  auto gtao = gpu::createComputePipeline(context, pass.layout_.get(), "gtao.comp", "ambient occlusion (GTAO)");
  if (!gtao) return gtao.error();
  pass.gtao_ = std::move(gtao).value();
  auto denoise = gpu::createComputePipeline(context, pass.layout_.get(), "ao_denoise.comp", "ambient occlusion denoise");
  if (!denoise) return denoise.error();
  pass.denoise_ = std::move(denoise).value();
  return pass;
}

Status AmbientOcclusionPass::bindTargets(const FrameTargets& targets) {
  raw_ = {};
  auto raw = gpu::Image::create(*context_, {.format = kRawFormat,
                                            .extent = rawExtent(targets.extent),
                                            .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT,
                                            .category = gpu::MemoryCategory::RenderTargets,
                                            .name = "ambient occlusion raw"});
  if (!raw) return raw.error();
  raw_ = std::move(raw).value();
  rawState_ = {};
  const VkImageLayout sampled = frame::accessState(frame::Use::SampledCompute).layout;
  const VkImageLayout depth = frame::accessState(frame::Use::SampledDepthCompute).layout;
  const VkImageLayout storage = frame::accessState(frame::Use::StorageWriteCompute).layout;
  const VkSampler sampler = sampler_.get();
  auto write = [&](VkDescriptorSet& set, VkImageView source, VkImageView target, const char* name) {
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kAmbientOcclusionDepthBinding, targets.depth.view, sampler, depth),
        gpu::imageWrite(shared::kAmbientOcclusionNormalBinding, targets.normal.view, sampler, sampled),
        gpu::imageWrite(shared::kAmbientOcclusionSourceBinding, source, sampler, sampled),
        gpu::imageWrite(shared::kAmbientOcclusionTargetBinding, target, VK_NULL_HANDLE, storage)};
    if (set == VK_NULL_HANDLE) {
      set = table_.allocate(writes, name);
    } else {
      table_.update(set, writes);
    }
  };
  // GTAO's set names the raw target as its (unread) source too: every binding is written.
  write(gtaoSet_, raw_.view(), raw_.view(), "ambient occlusion set");
  write(denoiseSet_, raw_.view(), targets.ambientOcclusion.view, "ambient occlusion denoise set");
  return success();
}

void AmbientOcclusionPass::addTo(frame::RenderGraph& graph, const FrameTargets& targets, const PassFrame& frame,
                                 const AmbientOcclusionSettings& settings) {
  push_ = {.radius = settings.radius, .strength = settings.strength, .depthTolerance = 0.02f, .padding0 = 0};
  frame::AccessState initial = rawState_;
  initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // fully rewritten every frame
  rawHandle_ = graph.importImage({.name = raw_.name(), .image = raw_.handle(), .range = raw_.fullRange(), .initial = initial});
  const VkExtent2D extent = targets.extent;
  const VkExtent2D raw = rawExtent(extent);
  graph.addPass("ambient occlusion",
                {{targets.depth.handle, frame::Use::SampledDepthCompute},
                 {targets.normal.handle, frame::Use::SampledCompute},
                 {rawHandle_, frame::Use::StorageWriteCompute}},
                {}, [this, &frame, raw](VkCommandBuffer commandBuffer) {
                  dispatch(commandBuffer, gtao_.get(), gtaoSet_, frame, raw);
                });
  graph.addPass("ambient occlusion denoise",
                {{targets.depth.handle, frame::Use::SampledDepthCompute},
                 {targets.normal.handle, frame::Use::SampledCompute},
                 {rawHandle_, frame::Use::SampledCompute},
                 {targets.ambientOcclusion.handle, frame::Use::StorageWriteCompute}},
                {}, [this, &frame, extent](VkCommandBuffer commandBuffer) {
                  dispatch(commandBuffer, denoise_.get(), denoiseSet_, frame, extent);
                });
}

void AmbientOcclusionPass::dispatch(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkDescriptorSet set,
                                    const PassFrame& frame, VkExtent2D extent) const {
  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  const VkDescriptorSet sets[2] = {frame.frameSet, set};
  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 2, sets, 0, nullptr);
  vkCmdPushConstants(commandBuffer, layout_.get(),
                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0,
                     sizeof(push_), &push_);
  vkCmdDispatch(commandBuffer, (extent.width + 7) / 8, (extent.height + 7) / 8, 1);
}

void AmbientOcclusionPass::finishFrame(const frame::RenderGraph& graph) {
  if (rawHandle_.valid()) rawState_ = graph.finalState(rawHandle_);
  rawHandle_ = {};
}

}  // namespace salamander::passes

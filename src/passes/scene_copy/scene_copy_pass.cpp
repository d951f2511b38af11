#include "passes/scene_copy/scene_copy_pass.h"

#include <algorithm>
#include <string>

#include "gpu/upload.h"

namespace salamander::passes {

namespace {

VkExtent2D levelExtent(VkExtent2D full, std::uint32_t level) {
  return {std::max(full.width >> level, 1u), std::max(full.height >> level, 1u)};
}

}  // namespace

Result<SceneCopyPass> SceneCopyPass::create(gpu::GpuContext& context) {
  SceneCopyPass pass;
  pass.context_ = &context;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_LINEAR,
                                               .minFilter = VK_FILTER_LINEAR,
                                               .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                               .maxLod = 0.0f,
                                               .name = "scene copy downsample sampler"});
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(
      context,
      {{shared::kSceneCopySourceBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
       {shared::kSceneCopyTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
      shared::kSceneCopyMaxMips, "scene copy");
  pass.layout_ = gpu::createPipelineLayout(context, {pass.table_.layout()}, sizeof(shared::SceneCopyPushConstants),
                                           "scene copy layout");
  auto downsample =
      gpu::createComputePipeline(context, pass.layout_.get(), "scene_copy_downsample.comp", "scene copy downsample");
  if (!downsample) return downsample.error();
  pass.downsample_ = std::move(downsample).value();
  return pass;
}

void SceneCopyPass::releaseImage() {
  levelViews_.clear();
  image_ = gpu::Image();
  lastStates_.clear();
  extent_ = {};
  hdrView_ = VK_NULL_HANDLE;
}

Status SceneCopyPass::allocate(VkExtent2D extent, VkImageView hdrView) {
  releaseImage();
  const std::uint32_t levels = std::min(gpu::mipCountFor(extent), shared::kSceneCopyMaxMips);
  auto image = gpu::Image::create(*context_, {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                              .extent = extent,
                                              .mipLevels = levels,
                                              .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT,
                                              .category = gpu::MemoryCategory::RenderTargets,
                                              .name = "scene copy"});
  if (!image) return image.error();
  image_ = std::move(image).value();
  const VkImageLayout sampled = frame::accessState(frame::Use::SampledCompute).layout;
  const VkImageLayout storage = frame::accessState(frame::Use::StorageWriteCompute).layout;
  for (std::uint32_t level = 0; level < levels; ++level) {
    levelViews_.push_back(
        image_.createView(VK_IMAGE_VIEW_TYPE_2D, level, 1, 0, 1, "scene copy level " + std::to_string(level)));
    const VkImageView source = level == 0 ? hdrView : levelViews_[level - 1].get();
    const std::vector<gpu::DescriptorWrite> writes = {
        gpu::imageWrite(shared::kSceneCopySourceBinding, source, sampler_.get(), sampled),
        gpu::imageWrite(shared::kSceneCopyTargetBinding, levelViews_[level].get(), VK_NULL_HANDLE, storage)};
    if (sets_[level] == VK_NULL_HANDLE) {
      sets_[level] = table_.allocate(writes, "scene copy set " + std::to_string(level));
    } else {
      table_.update(sets_[level], writes);
    }
  }
  lastStates_.assign(levels, frame::AccessState{});
  extent_ = extent;
  hdrView_ = hdrView;
  ++generation_;
  return success();
}

Result<SceneCopy> SceneCopyPass::addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent) {
  handles_.clear();
  if (!image_ || extent.width != extent_.width || extent.height != extent_.height || hdr.view != hdrView_) {
    // The first use or a resize (no frame in flight): the image and the sets are made again.
    SALAMANDER_TRY(allocate(extent, hdr.view));
  }
  const std::uint32_t levels = image_.mipLevels();
  for (std::uint32_t level = 0; level < levels; ++level) {
    frame::AccessState initial = lastStates_[level];
    initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // every level is fully rewritten each frame
    handles_.push_back(graph.importImage({.name = "scene copy level " + std::to_string(level),
                                          .image = image_.handle(),
                                          .range = {VK_IMAGE_ASPECT_COLOR_BIT, level, 1, 0, 1},
                                          .initial = initial}));
  }
  for (std::uint32_t level = 0; level < levels; ++level) {
    const frame::ImageHandle source = level == 0 ? hdr.handle : handles_[level - 1];
    const VkExtent2D target = levelExtent(extent, level);
    const VkDescriptorSet set = sets_[level];
    graph.addPass("scene copy " + std::to_string(level),
                  {{source, frame::Use::SampledCompute}, {handles_[level], frame::Use::StorageWriteCompute}}, {},
                  [this, set, target](VkCommandBuffer commandBuffer) {
                    const shared::SceneCopyPushConstants push{
                        .targetTexelSize = {1.0f / static_cast<float>(target.width),
                                            1.0f / static_cast<float>(target.height)},
                        .padding0 = 0,
                        .padding1 = 0};
                    vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, downsample_.get());
                    vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set,
                                            0, nullptr);
                    vkCmdPushConstants(commandBuffer, layout_.get(),
                                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT |
                                           VK_SHADER_STAGE_COMPUTE_BIT,
                                       0, sizeof(push), &push);
                    vkCmdDispatch(commandBuffer, (target.width + 7) / 8, (target.height + 7) / 8, 1);
                  });
  }
  return SceneCopy{.levels = handles_, .view = image_.view(), .extent = extent, .generation = generation_};
}

void SceneCopyPass::finishFrame(const frame::RenderGraph& graph) {
  for (std::size_t level = 0; level < handles_.size() && level < lastStates_.size(); ++level) {
    lastStates_[level] = graph.finalState(handles_[level]);
  }
  handles_.clear();
}

}  // namespace salamander::passes

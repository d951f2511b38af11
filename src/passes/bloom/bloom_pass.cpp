#include "passes/bloom/bloom_pass.h"

#include <algorithm>
#include <string>

#include "gpu/upload.h"

namespace salamander::passes {

namespace {

VkExtent2D levelExtent(VkExtent2D full, std::uint32_t level) {
  return {std::max(full.width >> (level + 1), 1u), std::max(full.height >> (level + 1), 1u)};
}

}  // namespace

Result<BloomPass> BloomPass::create(gpu::GpuContext& context) {
  BloomPass pass;
  pass.context_ = &context;
  pass.sampler_ = gpu::createSampler(context, {.magFilter = VK_FILTER_LINEAR,
                                               .minFilter = VK_FILTER_LINEAR,
                                               .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                               .addressU = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT,
                                               .addressV = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT,
                                               .maxLod = 0.0f,
                                               .name = "bloom sampler"});
  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  pass.table_ = gpu::DescriptorTable(context,
                                     {{shared::kBloomSourceBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, compute},
                                      {shared::kBloomTargetBinding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, compute}},
                                     2 * shared::kBloomMaxLevels + 1, "bloom");
  pass.layout_ = gpu::createPipelineLayout(context, {pass.table_.layout()}, sizeof(shared::BloomPushConstants),
                                           "bloom layout");
  auto downsample = gpu::createComputePipeline(context, pass.layout_.get(), "bloom_downsample.comp", "bloom downsample");
  if (!downsample) return downsample.error();
  pass.downsample_ = std::move(downsample).value();
  auto upsample = gpu::createComputePipeline(context, pass.layout_.get(), "bloom_upsample.comp", "bloom upsample");
  if (!upsample) return upsample.error();
  pass.upsample_ = std::move(upsample).value();
  auto composite = gpu::createComputePipeline(context, pass.layout_.get(), "bloom_composite.comp", "bloom composite");
  if (!composite) return composite.error();
  pass.composite_ = std::move(composite).value();
  return pass;
}

std::uint32_t BloomPass::levelCountFor(VkExtent2D extent) {
  std::uint32_t count = 0;
  while (count < shared::kBloomMaxLevels && (extent.width >> (count + 1)) >= 1 && (extent.height >> (count + 1)) >= 1) {
    ++count;
  }
  return count;
}

void BloomPass::releaseLevels() {
  levels_.clear();
  lastStates_.clear();
  extent_ = {};
  hdrView_ = VK_NULL_HANDLE;
}

VkDeviceSize BloomPass::bytes() const {
  VkDeviceSize total = 0;
  for (const gpu::Image& level : levels_) total += level.sizeInMemory();
  return total;
}

Status BloomPass::allocateLevels(VkExtent2D extent) {
  releaseLevels();
  const std::uint32_t count = levelCountFor(extent);
  for (std::uint32_t level = 0; level < count; ++level) {
    auto image = gpu::Image::create(*context_, {.format = VK_FORMAT_R16G16B16A16_SFLOAT,
                                                .extent = levelExtent(extent, level),
                                                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT,
                                                .category = gpu::MemoryCategory::RenderTargets,
                                                .name = "bloom level " + std::to_string(level)});
    if (!image) return image.error();
    levels_.push_back(std::move(image).value());
  }
  lastStates_.assign(count, frame::AccessState{});
  extent_ = extent;
  return success();
}

Status BloomPass::addTo(frame::RenderGraph& graph, const TargetImage& hdr, VkExtent2D extent, float strength) {
  handles_.clear();
  if (!(strength > 0.0f) || levelCountFor(extent) == 0) return success();
  const VkImageLayout sampled = frame::accessState(frame::Use::SampledCompute).layout;
  const VkImageLayout storage = frame::accessState(frame::Use::StorageWriteCompute).layout;
  if (extent.width != extent_.width || extent.height != extent_.height || hdr.view != hdrView_) {
    // Either the first use or a resize (no frame in flight): the sets are (re)written.
    SALAMANDER_TRY(allocateLevels(extent));
    hdrView_ = hdr.view;
    auto write = [&](VkDescriptorSet& set, VkImageView source, VkImageView target, const std::string& name) {
      const std::vector<gpu::DescriptorWrite> writes = {gpu::imageWrite(shared::kBloomSourceBinding, source, sampler_.get(), sampled),
                                                        gpu::imageWrite(shared::kBloomTargetBinding, target, VK_NULL_HANDLE, storage)};
      if (set == VK_NULL_HANDLE) {
        set = table_.allocate(writes, name);
      } else {
        table_.update(set, writes);
      }
    };
    for (std::size_t level = 0; level < levels_.size(); ++level) {
      write(downsampleSets_[level], level == 0 ? hdr.view : levels_[level - 1].view(), levels_[level].view(),
            "bloom downsample set " + std::to_string(level));
      if (level + 1 < levels_.size()) {
        write(upsampleSets_[level], levels_[level + 1].view(), levels_[level].view(),
              "bloom upsample set " + std::to_string(level));
      }
    }
    write(compositeSet_, levels_[0].view(), hdr.view, "bloom composite set");
  }

  for (std::size_t level = 0; level < levels_.size(); ++level) {
    frame::AccessState initial = lastStates_[level];
    initial.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // fully rewritten by its downsample every frame
    handles_.push_back(graph.importImage({.name = levels_[level].name(),
                                          .image = levels_[level].handle(),
                                          .range = levels_[level].fullRange(),
                                          .initial = initial}));
  }
  const std::uint32_t count = static_cast<std::uint32_t>(levels_.size());
  for (std::uint32_t level = 0; level < count; ++level) {
    const frame::ImageHandle source = level == 0 ? hdr.handle : handles_[level - 1];
    const VkExtent2D sourceExtent = level == 0 ? extent : levels_[level - 1].extent();
    const VkExtent2D targetExtent = levels_[level].extent();
    const VkDescriptorSet set = downsampleSets_[level];
    graph.addPass("bloom downsample " + std::to_string(level),
                  {{source, frame::Use::SampledCompute}, {handles_[level], frame::Use::StorageWriteCompute}}, {},
                  [this, set, sourceExtent, targetExtent](VkCommandBuffer commandBuffer) {
                    dispatch(commandBuffer, downsample_.get(), set, sourceExtent, targetExtent, 0.0f);
                  });
  }
  for (std::uint32_t level = count - 1; level-- > 0;) {
    const VkExtent2D sourceExtent = levels_[level + 1].extent();
    const VkExtent2D targetExtent = levels_[level].extent();
    const VkDescriptorSet set = upsampleSets_[level];
    graph.addPass("bloom upsample " + std::to_string(level),
                  {{handles_[level + 1], frame::Use::SampledCompute},
                   {handles_[level], frame::Use::StorageReadWriteCompute}},
                  {}, [this, set, sourceExtent, targetExtent](VkCommandBuffer commandBuffer) {
                    dispatch(commandBuffer, upsample_.get(), set, sourceExtent, targetExtent, 0.0f);
                  });
  }
  const VkExtent2D sourceExtent = levels_[0].extent();
  const VkDescriptorSet set = compositeSet_;
  const float clamped = std::min(strength, 1.0f);
  graph.addPass("bloom composite",
                {{handles_[0], frame::Use::SampledCompute}, {hdr.handle, frame::Use::StorageReadWriteCompute}}, {},
                [this, set, sourceExtent, extent, clamped](VkCommandBuffer commandBuffer) {
                  dispatch(commandBuffer, composite_.get(), set, sourceExtent, extent, clamped);
                });
  return success();
}

void BloomPass::dispatch(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkDescriptorSet set, VkExtent2D source,
                         VkExtent2D target, float strength) const {
  const shared::BloomPushConstants push{
      .sourceTexelSize = {1.0f / static_cast<float>(source.width), 1.0f / static_cast<float>(source.height)},
      .targetTexelSize = {1.0f / static_cast<float>(target.width), 1.0f / static_cast<float>(target.height)},
      .strength = strength,
      .levelWeight = 1.0f / static_cast<float>(levels_.size()),
      .padding0 = 0,
      .padding1 = 0};
  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.get(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(commandBuffer, layout_.get(),
                     VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0,
                     sizeof(push), &push);
  vkCmdDispatch(commandBuffer, (target.width + 7) / 8, (target.height + 7) / 8, 1);
}

void BloomPass::finishFrame(const frame::RenderGraph& graph) {
  for (std::size_t level = 0; level < handles_.size() && level < lastStates_.size(); ++level) {
    lastStates_[level] = graph.finalState(handles_[level]);
  }
}

}  // namespace salamander::passes

#include "passes/ibl_bake/bake_stages.h"
#include "gpu/device_commands.h"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "passes/ibl_bake/readback.h"

namespace salamander::passes::ibl {

namespace {

using frame::Use;

constexpr VkShaderStageFlags kPushStages =  // gpu::createPipelineLayout's push constant range
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

Status createPipeline(gpu::GpuContext& context, VkPipelineLayout layout, const char* shader, const char* name,
                      gpu::UniquePipeline* pipeline) {
  auto created = gpu::createComputePipeline(context, layout, shader, name);
  if (!created) return created.error();
  *pipeline = std::move(*created);
  return success();
}

VkDescriptorSet allocateSourceTarget(BakeKernels& kernels, const FilterSource& source, VkImageView target,
                                     const std::string& name) {
  return kernels.sourceTargetTable.allocate(
      {gpu::imageWrite(shared::kIblSourceBinding, source.cube.view(), source.sampler,
                       frame::accessState(Use::SampledCompute).layout),
       gpu::imageWrite(shared::kIblTargetBinding, target, VK_NULL_HANDLE,
                       frame::accessState(Use::StorageWriteCompute).layout)},
      name);
}

shared::IblFilterParameters filterParameters(const FilterSource& source, std::uint32_t faceSize,
                                             std::uint32_t sampleCount, float roughness) {
  return {.faceSize = faceSize,
          .sampleCount = sampleCount,
          .sourceFaceSize = static_cast<float>(source.cube.extent().width),
          .sourceMaxLod = static_cast<float>(source.cube.mipLevels() - 1),
          .roughness = roughness,
          .lodBias = source.lodBias};
}

frame::ImageHandle importSource(frame::RenderGraph& graph, const FilterSource& source) {
  return graph.importImage({.name = source.cube.name(),
                            .image = source.cube.handle(),
                            .range = source.cube.fullRange(),
                            .initial = environmentReadState()});
}

}  // namespace

Result<BakeKernels> createBakeKernels(gpu::GpuContext& context, std::uint32_t sourceTargetSets) {
  BakeKernels kernels;
  kernels.sourceTargetTable = gpu::DescriptorTable(
      context,
      {{.binding = shared::kIblSourceBinding, .type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
        .stages = VK_SHADER_STAGE_COMPUTE_BIT},
       {.binding = shared::kIblTargetBinding, .type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
        .stages = VK_SHADER_STAGE_COMPUTE_BIT}},
      sourceTargetSets, "ibl source+target");
  kernels.targetTable = gpu::DescriptorTable(
      context,
      {{.binding = shared::kIblTargetBinding, .type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
        .stages = VK_SHADER_STAGE_COMPUTE_BIT}},
      1, "ibl target");
  kernels.equirectLayout = gpu::createPipelineLayout(context, {kernels.sourceTargetTable.layout()},
                                                     sizeof(shared::IblEquirectParameters), "ibl equirect layout");
  kernels.filterLayout = gpu::createPipelineLayout(context, {kernels.sourceTargetTable.layout()},
                                                   sizeof(shared::IblFilterParameters), "ibl filter layout");
  kernels.lutLayout = gpu::createPipelineLayout(context, {kernels.targetTable.layout()},
                                                sizeof(shared::IblBrdfLutParameters), "ibl brdf lut layout");
  SALAMANDER_TRY(createPipeline(context, kernels.equirectLayout.get(), "ibl_equirect_to_cube.comp",
                                "ibl equirect to cube", &kernels.equirect));
  SALAMANDER_TRY(createPipeline(context, kernels.filterLayout.get(), "ibl_irradiance.comp", "ibl irradiance",
                                &kernels.irradiance));
  SALAMANDER_TRY(createPipeline(context, kernels.filterLayout.get(), "ibl_prefilter.comp", "ibl prefilter",
                                &kernels.prefilter));
  SALAMANDER_TRY(createPipeline(context, kernels.filterLayout.get(), "ibl_prefilter_charlie.comp",
                                "ibl charlie prefilter", &kernels.charliePrefilter));
  SALAMANDER_TRY(createPipeline(context, kernels.lutLayout.get(), "ibl_brdf_lut.comp", "ibl brdf lut",
                                &kernels.brdfLut));
  return kernels;
}

std::uint32_t mipSize(std::uint32_t size, std::uint32_t mip) { return std::max(1u, size >> mip); }

VkImageSubresourceRange mipRange(const gpu::Image& image, std::uint32_t mip) {
  return {.aspectMask = image.aspect(), .baseMipLevel = mip, .levelCount = 1, .baseArrayLayer = 0,
          .layerCount = image.layers()};
}

frame::RenderGraph makeGraph(const gpu::GpuContext& context) {
  frame::RenderGraph graph;
  graph.setLabelFunctions(context.beginLabelFunction(), context.endLabelFunction());
  return graph;
}

void finishSampled(frame::RenderGraph& graph, frame::ImageHandle image) {
  graph.finalUse(image, Use::SampledFragment);
  graph.finalUse(image, Use::SampledCompute);
}

void runGraph(gpu::GpuContext& context, frame::RenderGraph& graph, const char* description) {
  graph.compile();
  context.immediateSubmit([&](VkCommandBuffer commandBuffer) { graph.execute(commandBuffer, nullptr); },
                          description);
}

void dispatchKernel(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                    const void* parameters, std::uint32_t parameterBytes, std::uint32_t size, std::uint32_t layers) {
  const std::uint32_t groups = (size + shared::kIblGroupSize - 1) / shared::kIblGroupSize;
  vkCmdBindPipeline(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(commandBuffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(commandBuffer, layout, kPushStages, 0, parameterBytes, parameters);
  vkCmdDispatch(commandBuffer, groups, groups, layers);
}

void blitMip(VkCommandBuffer commandBuffer, const gpu::Image& image, std::uint32_t mip) {
  const VkExtent2D extent = image.extent();
  const VkOffset3D source{static_cast<std::int32_t>(mipSize(extent.width, mip - 1)),
                          static_cast<std::int32_t>(mipSize(extent.height, mip - 1)), 1};
  const VkOffset3D destination{static_cast<std::int32_t>(mipSize(extent.width, mip)),
                               static_cast<std::int32_t>(mipSize(extent.height, mip)), 1};
  VkImageBlit2 region{
      .sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2,
      .srcSubresource = {.aspectMask = image.aspect(), .mipLevel = mip - 1, .baseArrayLayer = 0,
                         .layerCount = image.layers()},
      .srcOffsets = {{0, 0, 0}, source},
      .dstSubresource = {.aspectMask = image.aspect(), .mipLevel = mip, .baseArrayLayer = 0,
                         .layerCount = image.layers()},
      .dstOffsets = {{0, 0, 0}, destination},
  };
  VkBlitImageInfo2 blit{
      .sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2,
      .srcImage = image.handle(),
      .srcImageLayout = frame::accessState(Use::TransferSource).layout,
      .dstImage = image.handle(),
      .dstImageLayout = frame::accessState(Use::TransferDestination).layout,
      .regionCount = 1,
      .pRegions = &region,
      .filter = VK_FILTER_LINEAR,
  };
  gpu::deviceCommands().blitImage2(commandBuffer, &blit);
}

std::vector<frame::ImageHandle> importMips(frame::RenderGraph& graph, const gpu::Image& image,
                                           const frame::AccessState& mip0Initial) {
  std::vector<frame::ImageHandle> mips;
  for (std::uint32_t mip = 0; mip < image.mipLevels(); ++mip) {
    // Mips past 0 are about to be overwritten: UNDEFINED discards whatever they held.
    mips.push_back(graph.importImage({.name = fmt::format("{} mip {}", image.name(), mip),
                                      .image = image.handle(),
                                      .range = mipRange(image, mip),
                                      .initial = mip == 0 ? mip0Initial : frame::AccessState{}}));
  }
  return mips;
}

void addMipChain(frame::RenderGraph& graph, const gpu::Image& image, const std::vector<frame::ImageHandle>& mips) {
  for (std::uint32_t mip = 1; mip < image.mipLevels(); ++mip) {
    graph.addPass(fmt::format("{} mip {}", image.name(), mip),
                  {{mips[mip - 1], Use::TransferSource}, {mips[mip], Use::TransferDestination}}, {},
                  [&image, mip](VkCommandBuffer commandBuffer) { blitMip(commandBuffer, image, mip); });
  }
}

void bakeIrradiance(gpu::GpuContext& context, BakeKernels& kernels, const FilterSource& source,
                    const gpu::Image& irradiance, std::uint32_t sampleCount) {
  const std::uint32_t size = irradiance.extent().width;
  gpu::UniqueImageView view = irradiance.createView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, 1, 0, 6, "ibl irradiance storage");
  VkDescriptorSet set = allocateSourceTarget(kernels, source, view.get(), "ibl irradiance");
  const shared::IblFilterParameters parameters = filterParameters(source, size, sampleCount, 0.0f);

  frame::RenderGraph graph = makeGraph(context);
  const frame::ImageHandle input = importSource(graph, source);
  const frame::ImageHandle output = graph.importImage(
      {.name = irradiance.name(), .image = irradiance.handle(), .range = irradiance.fullRange(), .initial = {}});
  graph.addPass("ibl irradiance", {{input, Use::SampledCompute}, {output, Use::StorageWriteCompute}}, {},
                [&](VkCommandBuffer commandBuffer) {
                  dispatchKernel(commandBuffer, kernels.irradiance.get(), kernels.filterLayout.get(), set, parameters,
                                 size, 6);
                });
  finishSampled(graph, output);
  runGraph(context, graph, "ibl irradiance");
}

void bakePrefiltered(gpu::GpuContext& context, BakeKernels& kernels, const FilterSource& source,
                     const gpu::Image& prefiltered, std::uint32_t sampleCount, VkPipeline kernel) {
  const std::uint32_t mips = prefiltered.mipLevels();
  const std::uint32_t size = prefiltered.extent().width;
  frame::RenderGraph graph = makeGraph(context);
  const frame::ImageHandle input = importSource(graph, source);
  std::vector<gpu::UniqueImageView> views;
  std::vector<VkDescriptorSet> sets;
  std::vector<shared::IblFilterParameters> parameters;
  for (std::uint32_t mip = 0; mip < mips; ++mip) {
    const float roughness = mips > 1 ? static_cast<float>(mip) / static_cast<float>(mips - 1) : 0.0f;
    views.push_back(prefiltered.createView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, mip, 1, 0, 6,
                                           fmt::format("ibl prefiltered mip {} storage", mip)));
    sets.push_back(allocateSourceTarget(kernels, source, views.back().get(), fmt::format("ibl prefilter mip {}", mip)));
    parameters.push_back(filterParameters(source, mipSize(size, mip), sampleCount, roughness));
  }
  for (std::uint32_t mip = 0; mip < mips; ++mip) {
    // One graph resource per mip: each pass writes only its own mip.
    const frame::ImageHandle output = graph.importImage({.name = fmt::format("{} mip {}", prefiltered.name(), mip),
                                                         .image = prefiltered.handle(),
                                                         .range = mipRange(prefiltered, mip),
                                                         .initial = {}});
    graph.addPass(fmt::format("ibl prefilter mip {} (roughness {:.2f})", mip, parameters[mip].roughness),
                  {{input, Use::SampledCompute}, {output, Use::StorageWriteCompute}}, {},
                  [&, mip](VkCommandBuffer commandBuffer) {
                    dispatchKernel(commandBuffer, kernel, kernels.filterLayout.get(), sets[mip],
                                   parameters[mip], parameters[mip].faceSize, 6);
                  });
    finishSampled(graph, output);
  }
  runGraph(context, graph, "ibl prefilter");
}

void bakeBrdfLut(gpu::GpuContext& context, BakeKernels& kernels, const gpu::Image& lut, std::uint32_t sampleCount) {
  const std::uint32_t size = lut.extent().width;
  VkDescriptorSet set = kernels.targetTable.allocate(
      {gpu::imageWrite(shared::kIblTargetBinding, lut.view(), VK_NULL_HANDLE,
                       frame::accessState(Use::StorageWriteCompute).layout)},
      "ibl brdf lut");
  const shared::IblBrdfLutParameters parameters{.size = size, .sampleCount = sampleCount};
  frame::RenderGraph graph = makeGraph(context);
  const frame::ImageHandle output =
      graph.importImage({.name = lut.name(), .image = lut.handle(), .range = lut.fullRange(), .initial = {}});
  graph.addPass("ibl brdf lut", {{output, Use::StorageWriteCompute}}, {}, [&](VkCommandBuffer commandBuffer) {
    dispatchKernel(commandBuffer, kernels.brdfLut.get(), kernels.lutLayout.get(), set, parameters, size, 1);
  });
  finishSampled(graph, output);
  runGraph(context, graph, "ibl brdf lut");
}

}  // namespace salamander::passes::ibl

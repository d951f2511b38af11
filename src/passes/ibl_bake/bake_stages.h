// Internal to the IBL bake: its compute pipelines, the helpers every stage shares, and the three filter
// stages (irradiance, prefiltered specular, BRDF LUT). Each stage is one render graph in one immediate
// submission; its images start UNDEFINED and end in environmentReadState() (readback.h).
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "frame/render_graph.h"
#include "gpu/descriptors.h"
#include "gpu/pipelines.h"
#include "gpu/resources.h"
#include "shared/ibl_types.h"

namespace salamander::passes::ibl {

struct BakeKernels {
  gpu::DescriptorTable sourceTargetTable;  // kIblSourceBinding sampler + kIblTargetBinding storage image
  gpu::DescriptorTable targetTable;        // kIblTargetBinding only (the BRDF LUT)
  gpu::UniquePipelineLayout equirectLayout;
  gpu::UniquePipelineLayout filterLayout;
  gpu::UniquePipelineLayout lutLayout;
  gpu::UniquePipeline equirect;
  gpu::UniquePipeline irradiance;
  gpu::UniquePipeline prefilter;
  gpu::UniquePipeline charliePrefilter;  // the sheen cube (ibl_prefilter_charlie.comp)
  gpu::UniquePipeline brdfLut;
};

// `sourceTargetSets`: how many sets the sampler + storage table must be able to allocate.
Result<BakeKernels> createBakeKernels(gpu::GpuContext& context, std::uint32_t sourceTargetSets);

std::uint32_t mipSize(std::uint32_t size, std::uint32_t mip);
// All layers of one mip.
VkImageSubresourceRange mipRange(const gpu::Image& image, std::uint32_t mip);
// A graph with the context's debug labels.
frame::RenderGraph makeGraph(const gpu::GpuContext& context);
// Requests the end state of every baked image: sampled by fragment or compute shaders.
void finishSampled(frame::RenderGraph& graph, frame::ImageHandle image);
// Compiles `graph` and records it into one immediate submission (which waits).
void runGraph(gpu::GpuContext& context, frame::RenderGraph& graph, const char* description);

// Binds `pipeline` with `set` and the push constants, and covers size x size texels of `layers` layers
// with kIblGroupSize^2 workgroups.
void dispatchKernel(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                    const void* parameters, std::uint32_t parameterBytes, std::uint32_t size, std::uint32_t layers);
template <typename Parameters>
void dispatchKernel(VkCommandBuffer commandBuffer, VkPipeline pipeline, VkPipelineLayout layout, VkDescriptorSet set,
                    const Parameters& parameters, std::uint32_t size, std::uint32_t layers) {
  dispatchKernel(commandBuffer, pipeline, layout, set, &parameters, sizeof(Parameters), size, layers);
}

// Linear blit of every layer of mip `mip - 1` (TRANSFER_SRC) into mip `mip` (TRANSFER_DST).
void blitMip(VkCommandBuffer commandBuffer, const gpu::Image& image, std::uint32_t mip);
// Imports every mip of `image` as its own graph resource (all layers), so that the graph derives per-mip
// transitions: mip 0 starts in `mip0Initial`, the others UNDEFINED (their contents are discarded).
std::vector<frame::ImageHandle> importMips(frame::RenderGraph& graph, const gpu::Image& image,
                                           const frame::AccessState& mip0Initial);
// Adds the passes that fill mips 1.. of `image` by linear blits down the chain (`mips` from importMips).
void addMipChain(frame::RenderGraph& graph, const gpu::Image& image, const std::vector<frame::ImageHandle>& mips);

// The environment cube every filter reads: in environmentReadState(), all mips complete.
struct FilterSource {
  const gpu::Image& cube;
  VkSampler sampler;  // linear, mipmapped
  float lodBias;      // added to the PDF-derived source mip
};

void bakeIrradiance(gpu::GpuContext& context, BakeKernels& kernels, const FilterSource& source,
                    const gpu::Image& irradiance, std::uint32_t sampleCount);
// Mip m holds roughness m / (mips - 1) (roughness 0 when there is one mip). `kernel`: kernels.prefilter (GGX)
// or kernels.charliePrefilter (the sheen cube).
void bakePrefiltered(gpu::GpuContext& context, BakeKernels& kernels, const FilterSource& source,
                     const gpu::Image& prefiltered, std::uint32_t sampleCount, VkPipeline kernel);
void bakeBrdfLut(gpu::GpuContext& context, BakeKernels& kernels, const gpu::Image& lut, std::uint32_t sampleCount);

}  // namespace salamander::passes::ibl

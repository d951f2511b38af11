// bakeEnvironment: four stages, each one render graph recorded into one immediate submission so that the
// CPU wall time around it (recording + GPU work + wait) is the stage's time:
//   1. cube:       panorama upload and mip chain, equirect -> environment cube mip 0, blits down its mips;
//   2. irradiance: cosine-lobe convolution of the environment cube;
//   3. prefilter:  GGX convolution per roughness mip (mip 0, roughness 0, is a resampled environment);
//   4. BRDF LUT:   split-sum scale/bias table.
// Every barrier comes from the graphs; the only other synchronization is the Uploader's own (load time).
#include "passes/ibl_bake/environment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>

#include "core/log.h"
#include "frame/render_graph.h"
#include "gpu/upload.h"
#include "passes/ibl_bake/bake_stages.h"
#include "passes/ibl_bake/readback.h"

namespace salamander::passes {

namespace {

using frame::Use;
using ibl::BakeKernels;
using ibl::FilterSource;

constexpr VkFormat kCubeFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kLutFormat = VK_FORMAT_R16G16_SFLOAT;
// Added to the PDF-derived source mip of filtered importance sampling. 0 is the Sample Viewer's value
// (ibl_sampler.js lodBias = 0.0) with its formula 0.5 log2(6 size^2 / (N pdf)), which is already
// 0.5 log2(4 pi) = 1.83 mips blurrier than the exact solid-angle match. Measured on a sky dome
// L = max(w.y, 0) (closed form 2/3 at n = +Y): bias 0 gives -5%, +1 (GPU Gems 3's bias) -18%, -1.83 <1%.
constexpr float kSourceLodBias = 0.0f;
constexpr float kHalfMax = 65504.0f;

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool hasFeatures(const gpu::GpuContext& context, VkFormat format, VkFormatFeatureFlags features) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
  return (properties.optimalTilingFeatures & features) == features;
}

Status validate(const gpu::GpuContext& context, const scene::HdrImage& panorama, const EnvironmentSettings& settings) {
  if (panorama.width == 0 || panorama.height == 0 ||
      panorama.rgba.size() != static_cast<std::size_t>(panorama.width) * panorama.height * 4) {
    return makeError("environment bake: the panorama is empty or its pixels do not match its {}x{} size",
                     panorama.width, panorama.height);
  }
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  if (panorama.width > limits.maxImageDimension2D || panorama.height > limits.maxImageDimension2D) {
    return makeError("environment bake: the {}x{} panorama exceeds the device's 2D image limit of {}",
                     panorama.width, panorama.height, limits.maxImageDimension2D);
  }
  for (const auto& [size, what] : {std::pair{settings.cubeSize, "cube"}, {settings.irradianceSize, "irradiance"},
                                   {settings.prefilteredSize, "prefiltered"}}) {
    if (size == 0 || size > limits.maxImageDimensionCube) {
      return makeError("environment bake: {} size {} must be in [1, {}]", what, size, limits.maxImageDimensionCube);
    }
  }
  if (settings.brdfLutSize == 0 || settings.brdfLutSize > limits.maxImageDimension2D) {
    return makeError("environment bake: BRDF LUT size {} must be in [1, {}]", settings.brdfLutSize,
                     limits.maxImageDimension2D);
  }
  if (settings.specularSamples == 0 || settings.irradianceSamples == 0 || settings.brdfSamples == 0) {
    return makeError("environment bake: sample counts must be positive");
  }
  if (settings.prefilteredMips == 0) return makeError("environment bake: prefilteredMips must be positive");
  constexpr VkFormatFeatureFlags kCubeFeatures =
      VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
      VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  constexpr VkFormatFeatureFlags kLutFeatures = VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT |
                                                VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                                VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
  if (!hasFeatures(context, kCubeFormat, kCubeFeatures) || !hasFeatures(context, kLutFormat, kLutFeatures)) {
    return makeError("environment bake: the device cannot write RGBA16F/RG16F storage images with linear filtering");
  }
  return success();
}

Result<gpu::Image> createImage(gpu::GpuContext& context, VkFormat format, std::uint32_t size, std::uint32_t mips,
                               bool cube, VkImageUsageFlags extraUsage, const std::string& name) {
  return gpu::Image::create(context, {.format = format,
                                      .extent = {size, size},
                                      .mipLevels = mips,
                                      .layers = cube ? 6u : 1u,
                                      .cube = cube,
                                      .usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extraUsage,
                                      .category = gpu::MemoryCategory::Textures,
                                      .name = name});
}

// The panorama as a 2D texture with a full mip chain (mips 1.. are filled by bakeCube's graph): RGBA32F
// where it can be filtered and blitted, else RGBA16F (clamped to the half-float range). Leaves mip 0 in
// environmentReadState().
Result<gpu::Image> uploadPanorama(gpu::GpuContext& context, const scene::HdrImage& panorama) {
  constexpr VkFormatFeatureFlags kNeeded = VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                           VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT;
  const bool fullFloat = hasFeatures(context, VK_FORMAT_R32G32B32A32_SFLOAT, kNeeded);
  const VkExtent2D extent{panorama.width, panorama.height};
  auto texture = gpu::Image::create(
      context, {.format = fullFloat ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R16G16B16A16_SFLOAT,
                .extent = extent,
                .mipLevels = gpu::mipCountFor(extent),
                .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                .category = gpu::MemoryCategory::Textures,
                .name = "ibl panorama"});
  if (!texture) return texture.error();
  std::vector<std::uint16_t> halves;
  std::span<const std::uint8_t> bytes;
  if (fullFloat) {
    bytes = std::span(reinterpret_cast<const std::uint8_t*>(panorama.rgba.data()),
                      panorama.rgba.size() * sizeof(float));
  } else {
    halves.reserve(panorama.rgba.size());
    for (float value : panorama.rgba) halves.push_back(glm::packHalf1x16(std::clamp(value, -kHalfMax, kHalfMax)));
    bytes = std::span(reinterpret_cast<const std::uint8_t*>(halves.data()), halves.size() * sizeof(std::uint16_t));
  }
  // A small ring: the panorama goes through a one-off staging buffer of its own size.
  gpu::Uploader uploader(context, 64u << 10);
  SALAMANDER_TRY(uploader.uploadImage(*texture, bytes, false));
  uploader.flush();
  return texture;
}

// Stage 1. Every mip of the panorama and of the cube is its own graph resource, so that the graph derives
// the per-mip transitions of the blit chains (mip m-1 TransferSource -> mip m TransferDestination).
Status bakeCube(gpu::GpuContext& context, BakeKernels& kernels, const scene::HdrImage& panorama,
                const gpu::Image& cube) {
  auto texture = uploadPanorama(context, panorama);
  if (!texture) return texture.error();
  gpu::UniqueSampler panoramaSampler = gpu::createSampler(
      context, {.addressU = VK_SAMPLER_ADDRESS_MODE_REPEAT, .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                .name = "ibl panorama sampler"});
  const std::uint32_t size = cube.extent().width;
  gpu::UniqueImageView mip0View =
      cube.createView(VK_IMAGE_VIEW_TYPE_2D_ARRAY, 0, 1, 0, 6, "ibl environment mip 0 storage");
  VkDescriptorSet set = kernels.sourceTargetTable.allocate(
      {gpu::imageWrite(shared::kIblSourceBinding, texture->view(), panoramaSampler.get(),
                       frame::accessState(Use::SampledCompute).layout),
       gpu::imageWrite(shared::kIblTargetBinding, mip0View.get(), VK_NULL_HANDLE,
                       frame::accessState(Use::StorageWriteCompute).layout)},
      "ibl equirect to cube");
  // A cube texel spans about (pi/2) / size radians, a panorama texel 2 pi / width: read the panorama mip
  // whose texels match, so that large panoramas are averaged rather than point-sampled.
  const shared::IblEquirectParameters parameters{
      .faceSize = size,
      .sourceLod = std::max(0.0f, std::log2(static_cast<float>(panorama.width) / (4.0f * static_cast<float>(size))))};

  frame::RenderGraph graph = ibl::makeGraph(context);
  const std::vector<frame::ImageHandle> panoramaMips = ibl::importMips(graph, *texture, environmentReadState());
  ibl::addMipChain(graph, *texture, panoramaMips);
  const std::vector<frame::ImageHandle> cubeMips = ibl::importMips(graph, cube, {});
  std::vector<frame::ImageUse> equirectUses{{cubeMips[0], Use::StorageWriteCompute}};
  for (frame::ImageHandle mip : panoramaMips) equirectUses.push_back({mip, Use::SampledCompute});
  graph.addPass("ibl equirect to cube", std::move(equirectUses), {}, [&](VkCommandBuffer commandBuffer) {
    ibl::dispatchKernel(commandBuffer, kernels.equirect.get(), kernels.equirectLayout.get(), set, parameters, size,
                        6);
  });
  ibl::addMipChain(graph, cube, cubeMips);
  for (frame::ImageHandle mip : cubeMips) ibl::finishSampled(graph, mip);
  ibl::runGraph(context, graph, "ibl environment cube");
  return success();
}

}  // namespace

EnvironmentSettings sampleViewerEnvironmentSettings() {
  EnvironmentSettings settings;
  settings.irradianceSize = 256;
  settings.brdfLutSize = 1024;
  return settings;
}

Result<Environment> bakeEnvironment(gpu::GpuContext& context, const scene::HdrImage& panorama,
                                    const EnvironmentSettings& settings) {
  SALAMANDER_TRY(validate(context, panorama, settings));
  const auto bakeStart = Clock::now();
  Environment environment;
  // A small prefiltered cube cannot hold every requested roughness mip: the roughness steps then widen
  // (mip m is still roughness m / (mips - 1)), and Environment::prefilteredMips tells the lighting.
  environment.prefilteredMips =
      std::min(settings.prefilteredMips, gpu::mipCountFor({settings.prefilteredSize, settings.prefilteredSize}));
  if (environment.prefilteredMips != settings.prefilteredMips) {
    log::warn("IBL bake: a {}-texel prefiltered cube has {} mips, not the {} requested", settings.prefilteredSize,
              environment.prefilteredMips, settings.prefilteredMips);
  }
  {
    auto cube = createImage(context, kCubeFormat, settings.cubeSize,
                            gpu::mipCountFor({settings.cubeSize, settings.cubeSize}), true,
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT, "ibl environment cube");
    if (!cube) return cube.error();
    environment.environmentCube = std::move(*cube);
    auto irradiance = createImage(context, kCubeFormat, settings.irradianceSize, 1, true, 0, "ibl irradiance cube");
    if (!irradiance) return irradiance.error();
    environment.irradianceCube = std::move(*irradiance);
    auto prefiltered = createImage(context, kCubeFormat, settings.prefilteredSize, environment.prefilteredMips, true,
                                   0, "ibl prefiltered cube");
    if (!prefiltered) return prefiltered.error();
    environment.prefilteredCube = std::move(*prefiltered);
    const std::uint32_t charlieSize = std::max(settings.prefilteredSize / 2, 1u << (environment.prefilteredMips - 1));
    auto charlie = createImage(context, kCubeFormat, charlieSize, environment.prefilteredMips, true, 0,
                               "ibl charlie cube");
    if (!charlie) return charlie.error();
    environment.charlieCube = std::move(*charlie);
    auto lut = createImage(context, kLutFormat, settings.brdfLutSize, 1, false, 0, "ibl brdf lut");
    if (!lut) return lut.error();
    environment.brdfLut = std::move(*lut);
  }
  environment.cubeSampler = gpu::createSampler(
      context, {.addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                .name = "ibl cube sampler"});
  environment.lutSampler = gpu::createSampler(
      context, {.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST, .addressU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                .addressV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, .maxLod = 0.0f, .name = "ibl lut sampler"});

  // Sets: equirect, irradiance, one per prefiltered mip and one per Charlie mip.
  auto kernels = ibl::createBakeKernels(context, 2 + 2 * environment.prefilteredMips);
  if (!kernels) return kernels.error();

  auto start = Clock::now();
  SALAMANDER_TRY(bakeCube(context, *kernels, panorama, environment.environmentCube));
  environment.timings.cubeMs = millisecondsSince(start);

  const FilterSource source{
      .cube = environment.environmentCube, .sampler = environment.cubeSampler.get(), .lodBias = kSourceLodBias};
  start = Clock::now();
  ibl::bakeIrradiance(context, *kernels, source, environment.irradianceCube, settings.irradianceSamples);
  environment.timings.irradianceMs = millisecondsSince(start);

  start = Clock::now();
  ibl::bakePrefiltered(context, *kernels, source, environment.prefilteredCube, settings.specularSamples,
                       kernels->prefilter.get());
  ibl::bakePrefiltered(context, *kernels, source, environment.charlieCube, settings.sheenSamples,
                       kernels->charliePrefilter.get());
  environment.timings.prefilterMs = millisecondsSince(start);

  start = Clock::now();
  ibl::bakeBrdfLut(context, *kernels, environment.brdfLut, settings.brdfSamples);
  environment.timings.brdfLutMs = millisecondsSince(start);

  log::info("IBL bake {:.0f} ms (cube {} {:.0f} ms, irradiance {} {:.0f} ms, prefiltered {}x{} mips {:.0f} ms, "
            "BRDF LUT {} {:.0f} ms)",
            millisecondsSince(bakeStart), settings.cubeSize, environment.timings.cubeMs, settings.irradianceSize,
            environment.timings.irradianceMs, settings.prefilteredSize, environment.prefilteredMips,
            environment.timings.prefilterMs, settings.brdfLutSize, environment.timings.brdfLutMs);
  return environment;
}

}  // namespace salamander::passes

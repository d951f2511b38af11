// The lighting environment baked at load time on the GPU from an equirectangular HDR image:
//   environment cube (mips, sampled sharp by the skybox), diffuse irradiance cube, GGX-prefiltered
//   specular cube (mip m holds roughness m / (mips - 1)), the Charlie-prefiltered sheen cube (the same
//   mips), and the split-sum BRDF LUT (NdotV, roughness) -> (scale, bias) for the Fresnel term.
// Orientation: cube texel for world direction r holds the panorama at the Sample Viewer's default
// rotation: w = (r.z, r.y, -r.x), u = 0.5 + atan2(w.z, w.x) / (2 pi), v = acos(w.y) / pi (src/scene/equirect.h).
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/result.h"
#include "gpu/resources.h"
#include "scene/hdr_image.h"

namespace salamander::passes {

// Defaults follow the Khronos glTF Sample Viewer's filtering (ibl_sampler.js, see docs/FIDELITY.md): a
// 256-texel cube; GGX prefiltered with 1024 samples into 5 mips of 256..16 texels, mip m holding roughness
// m / 4, looked up at lod = roughness * (mips - 1) (the viewer also writes a sixth mip at roughness 1.25 that
// its lookup never reads); Lambertian irradiance from 2048 samples; the split-sum LUT from 512 samples.
// Irradiance and LUT are stored smaller than the viewer's (256 and 1024 texels): both are smooth enough that
// bilinear filtering of the smaller tables changes renders by far less than one 8-bit step.
struct EnvironmentSettings {
  std::uint32_t cubeSize = 256;          // environment cube face size (mip 0)
  std::uint32_t irradianceSize = 32;
  std::uint32_t prefilteredSize = 256;   // mip 0 face size of the specular cube
  std::uint32_t prefilteredMips = 5;     // mip m holds roughness m / (prefilteredMips - 1)
  std::uint32_t specularSamples = 1024;  // GGX importance samples per texel
  std::uint32_t sheenSamples = 64;       // Charlie importance samples per texel (the viewer's sheen count)
  std::uint32_t irradianceSamples = 2048;
  std::uint32_t brdfLutSize = 128;
  std::uint32_t brdfSamples = 512;
};

// Exactly the Sample Viewer's sizes, irradiance and LUT included (slow on a CPU rasterizer: about 10^9 samples).
EnvironmentSettings sampleViewerEnvironmentSettings();

struct EnvironmentTimings {
  double cubeMs = 0.0;
  double irradianceMs = 0.0;
  double prefilterMs = 0.0;
  double brdfLutMs = 0.0;
};

struct Environment {
  gpu::Image environmentCube;  // R16G16B16A16_SFLOAT, 6 layers, full mips
  gpu::Image irradianceCube;   // R16G16B16A16_SFLOAT, 6 layers
  gpu::Image prefilteredCube;  // R16G16B16A16_SFLOAT, 6 layers, prefilteredMips mips
  // The same for the Charlie distribution: KHR_materials_sheen's IBL (lib/layered_material.glsl), mip m at
  // sheen roughness m / (mips - 1), half the prefiltered cube's face size (the lobe is wide).
  gpu::Image charlieCube;
  gpu::Image brdfLut;          // R16G16_SFLOAT (R scale, G bias)
  gpu::UniqueSampler cubeSampler;  // linear, mipmapped, clamp
  gpu::UniqueSampler lutSampler;   // linear, clamp, no mips
  std::uint32_t prefilteredMips = 0;
  EnvironmentTimings timings;
  // Every image ends in SHADER_READ_ONLY_OPTIMAL, ready for fragment and compute sampling.
};

Result<Environment> bakeEnvironment(gpu::GpuContext& context, const scene::HdrImage& panorama,
                                    const EnvironmentSettings& settings = {});

// `salamander ibl`: writes the BRDF LUT as a 16-bit PNG (columns NdotV 0..1 left to right, rows roughness
// 0 (first row) .. 1, R = scale, G = bias) and every cube face (environment mip 0, irradiance, each
// prefiltered mip) as Radiance .hdr into `directory`.
Status writeEnvironment(gpu::GpuContext& context, const Environment& environment, const std::filesystem::path& directory);

}  // namespace salamander::passes

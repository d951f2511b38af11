// writeEnvironment (`salamander ibl`): the baked images read back and written as files for inspection
// and comparison with other bakers. Faces are in Vulkan order +X, -X, +Y, -Y, +Z, -Z.
#include <cmath>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "passes/ibl_bake/environment.h"
#include "passes/ibl_bake/png16.h"
#include "passes/ibl_bake/readback.h"

namespace salamander::passes {

namespace {

// Writes every face of mip `mip` of `cube` as `<prefix>face<f>.hdr`.
Status writeCubeFaces(gpu::GpuContext& context, const gpu::Image& cube, std::uint32_t mip,
                      const std::filesystem::path& directory, const std::string& prefix) {
  auto faces = readImage(context, cube, mip, 0, 6);
  if (!faces) return faces.error();
  for (std::uint32_t face = 0; face < 6; ++face) {
    SALAMANDER_TRY(scene::writeHdr(directory / fmt::format("{}face{}.hdr", prefix, face), faces->width,
                                   faces->height, faces->layerRgba(face)));
  }
  return success();
}

std::uint16_t toUnorm16(float value) {
  const float clamped = std::fmin(std::fmax(value, 0.0f), 1.0f);  // also maps NaN to 0
  return static_cast<std::uint16_t>(std::lround(clamped * 65535.0f));
}

}  // namespace

Status writeEnvironment(gpu::GpuContext& context, const Environment& environment,
                        const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return makeError("cannot create '{}': {}", directory.string(), error.message());

  auto lut = readImage(context, environment.brdfLut, 0, 0, 1);
  if (!lut) return lut.error();
  // RGB with B = 0: R = scale, G = bias, rows = roughness from 0 (top), columns = NdotV.
  std::vector<std::uint16_t> samples;
  samples.reserve(static_cast<std::size_t>(lut->width) * lut->height * 3);
  for (std::uint32_t y = 0; y < lut->height; ++y) {
    for (std::uint32_t x = 0; x < lut->width; ++x) {
      samples.push_back(toUnorm16(lut->at(0, x, y, 0)));
      samples.push_back(toUnorm16(lut->at(0, x, y, 1)));
      samples.push_back(0);
    }
  }
  SALAMANDER_TRY(writePng16(directory / "brdf_lut.png", lut->width, lut->height, 3, samples));

  SALAMANDER_TRY(writeCubeFaces(context, environment.environmentCube, 0, directory, "environment_"));
  SALAMANDER_TRY(writeCubeFaces(context, environment.irradianceCube, 0, directory, "irradiance_"));
  for (std::uint32_t mip = 0; mip < environment.prefilteredCube.mipLevels(); ++mip) {
    SALAMANDER_TRY(writeCubeFaces(context, environment.prefilteredCube, mip, directory,
                                  fmt::format("prefiltered_mip{}_", mip)));
  }
  return success();
}

}  // namespace salamander::passes

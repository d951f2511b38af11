// Float RGBA images: Radiance .hdr environments (read and written by hdr_image.cpp itself) and procedural ones.
// Never includes Vulkan.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

#include "core/result.h"

namespace salamander::scene {

// Linear radiance, RGBA32F, row 0 is the top of the panorama.
struct HdrImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<float> rgba;
  [[nodiscard]] glm::vec4 texel(std::uint32_t x, std::uint32_t y) const;
};

// Reads a Radiance .hdr. Unknown header lines are skipped; truncated data, absurd sizes (either side over
// 32768) or a header without pixels are errors naming the file.
Result<HdrImage> loadHdr(const std::filesystem::path& path);

// A uniform environment of the given radiance (used by the white-furnace test).
HdrImage makeUniformEnvironment(glm::vec3 radiance, std::uint32_t width = 64, std::uint32_t height = 32);

// The default environment when no --env is given: a procedural sky (blue zenith, bright horizon, dark
// ground, a soft sun glow towards sunDirection) as an equirectangular image in the Sample Viewer's
// orientation convention (see docs/ARCHITECTURE.md).
HdrImage makeProceduralSky(glm::vec3 sunDirection, std::uint32_t width = 512, std::uint32_t height = 256);

// Writes RGB of an image as Radiance .hdr (for `salamander ibl`).
Status writeHdr(const std::filesystem::path& path, std::uint32_t width, std::uint32_t height,
                const std::vector<float>& rgba);

}  // namespace salamander::scene
